// Products of the named CGA types against the reference model (reference_pairs.hpp).
#include "reference_pairs.hpp"

VERSOR_REFERENCE_PAIRS_TEST(Trv)
VERSOR_REFERENCE_PAIRS_TEST(Pss)
VERSOR_REFERENCE_PAIRS_TEST(Ori)
VERSOR_REFERENCE_PAIRS_TEST(Inf)
VERSOR_REFERENCE_PAIRS_TEST(Bst)

// Products of the named CGA types against the reference model (reference_pairs.hpp).
#include "reference_pairs.hpp"

VERSOR_REFERENCE_PAIRS_TEST(Sca)
VERSOR_REFERENCE_PAIRS_TEST(Vec)
VERSOR_REFERENCE_PAIRS_TEST(Biv)
VERSOR_REFERENCE_PAIRS_TEST(Tri)

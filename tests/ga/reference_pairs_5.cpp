// Products of the named CGA types against the reference model (reference_pairs.hpp).
#include "reference_pairs.hpp"

VERSOR_REFERENCE_PAIRS_TEST(Drt)
VERSOR_REFERENCE_PAIRS_TEST(Tnv)
VERSOR_REFERENCE_PAIRS_TEST(Tnb)
VERSOR_REFERENCE_PAIRS_TEST(Tnt)

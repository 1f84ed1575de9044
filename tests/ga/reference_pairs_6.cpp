// Products of the named CGA types against the reference model (reference_pairs.hpp).
#include "reference_pairs.hpp"

VERSOR_REFERENCE_PAIRS_TEST(Rot)
VERSOR_REFERENCE_PAIRS_TEST(Trs)
VERSOR_REFERENCE_PAIRS_TEST(Mot)
VERSOR_REFERENCE_PAIRS_TEST(Dil)

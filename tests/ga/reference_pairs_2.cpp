// Products of the named CGA types against the reference model (reference_pairs.hpp).
#include "reference_pairs.hpp"

VERSOR_REFERENCE_PAIRS_TEST(Pnt)
VERSOR_REFERENCE_PAIRS_TEST(Par)
VERSOR_REFERENCE_PAIRS_TEST(Cir)
VERSOR_REFERENCE_PAIRS_TEST(Sph)

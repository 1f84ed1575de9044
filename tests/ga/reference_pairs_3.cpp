// Products of the named CGA types against the reference model (reference_pairs.hpp).
#include "reference_pairs.hpp"

VERSOR_REFERENCE_PAIRS_TEST(Flp)
VERSOR_REFERENCE_PAIRS_TEST(Lin)
VERSOR_REFERENCE_PAIRS_TEST(Dll)
VERSOR_REFERENCE_PAIRS_TEST(Pln)

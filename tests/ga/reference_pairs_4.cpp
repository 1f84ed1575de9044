// Products of the named CGA types against the reference model (reference_pairs.hpp).
#include "reference_pairs.hpp"

VERSOR_REFERENCE_PAIRS_TEST(Dlp)
VERSOR_REFERENCE_PAIRS_TEST(Mnk)
VERSOR_REFERENCE_PAIRS_TEST(Drv)
VERSOR_REFERENCE_PAIRS_TEST(Drb)

// The algebra tour: worked examples of thesis sections 2–3 printed with their types.
#pragma once

#include <ostream>

namespace versor::app {

// Prints the tour to `out`; returns the number of checks that failed (0 when the algebra agrees
// with the analytic values printed beside each example).
int run_tour(std::ostream& out);

}  // namespace versor::app

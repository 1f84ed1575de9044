// `versor table [--algebra cga|g3] [--json] [TYPE]` and `versor table --from A,B`: which one-operation
// expressions of named types make each type (thesis Appendix A, generated), and what one operation makes
// from given types; in CGA (the default) or G3, whose named types are Sca Vec Biv Tri Rot.
//
//     versor::app::run_table({.type = "Lin"}, std::cout, std::cerr);     // Lin: Pnt^Flp, ...
//     versor::app::run_table({.from = "Cir,Pnt"}, std::cout, std::cerr);  // Cir^Pnt -> Sph, ...
//     versor::app::run_table({.algebra = "g3", .type = "Rot"}, std::cout, std::cerr);  // Rot: Vec*Vec, ...
#pragma once

#include <ostream>
#include <string>

namespace versor::app {

struct TableOptions {
  std::string algebra = "cga";  // "cga" or "g3" (any case)
  bool json = false;
  std::string type;  // one type, or empty for all
  std::string from;  // comma-separated types: the "what can I produce" query
};
[[nodiscard]] int run_table(const TableOptions& options, std::ostream& out, std::ostream& err);

}  // namespace versor::app

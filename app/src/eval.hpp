// `versor eval [--algebra cga|g3] [--json] [--file F] EXPR`: evaluate an expression of the language
// (docs/expressions.md) in an algebra (CGA by default) and print its value and type; `versor table
// [--algebra cga|g3] [--json] [TYPE] [--from A,B]`: the finite-state-machine tables (thesis Appendix A).
// Both return the exit code: 0 ok, 1 error (message on `err`).
//
//     int code = versor::app::run_eval({.json = true, .expression = "point(1, 0, 0) ^ point(0, 1, 0)"},
//                                      std::cout, std::cerr);
#pragma once

#include <ostream>
#include <string>

namespace versor::app {

struct EvalOptions {
  std::string algebra = "cga";  // "cga" or "g3" (any case)
  bool json = false;
  std::string file;        // a program file, run before the expression
  std::string expression;  // may be empty when a file is given
};
[[nodiscard]] int run_eval(const EvalOptions& options, std::ostream& out, std::ostream& err);

}  // namespace versor::app

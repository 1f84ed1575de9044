// The finite-state-machine queries over the dispatch table's result sets (see versor/ga/runtime/fsm.hpp).
#include "versor/ga/runtime/fsm.hpp"

#include "versor/ga/runtime/dispatch.hpp"
#include "versor/ga/runtime/registry.hpp"

namespace versor::ga::runtime {

std::vector<std::string> producers(int type) {
  std::vector<std::string> out;
  if (type < 0 || type >= type_count) return out;
  const BladeSet want = type_set(type);
  const int scalar = type_index("Sca");
  constexpr BinaryOp ops[] = {BinaryOp::geometric, BinaryOp::outer, BinaryOp::left_contraction};
  for (int l = 0; l < type_count; ++l) {
    if (l == scalar) continue;
    for (int r = 0; r < type_count; ++r) {
      if (r == scalar) continue;
      for (BinaryOp op : ops)
        if (binary_entry(op, l, r).result == want)
          out.push_back(std::string(type_name(l)) + op_symbol(op) + std::string(type_name(r)));
    }
  }
  return out;
}

std::vector<Production> products_from(const std::vector<int>& types) {
  std::vector<Production> out;
  constexpr BinaryOp ops[] = {BinaryOp::geometric, BinaryOp::outer, BinaryOp::left_contraction, BinaryOp::commutator};
  for (int l : types) {
    if (l < 0 || l >= type_count) continue;
    for (int r : types) {
      if (r < 0 || r >= type_count) continue;
      for (BinaryOp op : ops) {
        const BladeSet s = binary_entry(op, l, r).result;
        if (s != 0) out.push_back({std::string(type_name(l)) + op_symbol(op) + std::string(type_name(r)), s});
      }
    }
    out.push_back({"dual(" + std::string(type_name(l)) + ")", unary_entry(UnaryOp::dual, l).result});
    out.push_back({"undual(" + std::string(type_name(l)) + ")", unary_entry(UnaryOp::undual, l).result});
  }
  return out;
}

}  // namespace versor::ga::runtime

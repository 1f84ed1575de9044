// The dispatch table (rows from dispatch_<op>_<k>.cpp), the generic sparse product for unnamed operands,
// and the linear operations of run-time values. See versor/ga/runtime/dispatch.hpp.
#include "versor/ga/runtime/dispatch.hpp"

#include <array>
#include <utility>

#include "dispatch_rows.hpp"
#include "versor/ga/plan.hpp"

namespace versor::ga::runtime {
namespace {

using Row = std::array<BinaryEntry, type_count>;

// rows[op * type_count + left]: the addresses of the explicitly instantiated rows (link-time constants).
constinit const std::array<const Row*, binary_op_count * type_count> rows =
    []<std::size_t... I>(std::index_sequence<I...>) {
      return std::array<const Row*, binary_op_count * type_count>{
          &detail::Row<static_cast<int>(I / type_count), static_cast<int>(I % type_count)>::entries...};
    }(std::make_index_sequence<binary_op_count * type_count>{});

// The product of every pair of CGA blades, per operation (the generic path's Cayley tables).
template <Product P>
constexpr std::array<BladeSum, max_blades * max_blades> blade_table = [] {
  std::array<BladeSum, max_blades * max_blades> t{};
  for (Mask a = 0; a < max_blades; ++a)
    for (Mask b = 0; b < max_blades; ++b) t[a * max_blades + b] = blade_product<Algebra, P>(a, b);
  return t;
}();
constexpr const std::array<BladeSum, max_blades * max_blades>* blade_tables[binary_op_count] = {
    &blade_table<Product::geometric>, &blade_table<Product::outer>, &blade_table<Product::left_contraction>,
    &blade_table<Product::commutator>};

// The blades of s in canonical order; returns their number.
int masks_of(BladeSet s, std::array<Mask, max_blades>& out) noexcept {
  int n = 0;
  for (Mask m : detail::canonical_masks)
    if (contains(s, m)) out[static_cast<std::size_t>(n++)] = m;
  return n;
}

// Fill out (set s) from a dense array indexed by mask.
void from_dense(BladeSet s, const std::array<double, max_blades>& dense, Value& out) noexcept {
  out.set = s;
  out.type = static_cast<std::int8_t>(named_index_of(s));
  out.size = static_cast<std::uint8_t>(std::popcount(s));
  std::size_t k = 0;
  for (Mask m : detail::canonical_masks)
    if (contains(s, m)) out.c[k++] = dense[m];
}

}  // namespace

const BinaryEntry& binary_entry(BinaryOp op, int left, int right) noexcept {
  return (*rows[static_cast<std::size_t>(static_cast<int>(op) * type_count + left)])[static_cast<std::size_t>(right)];
}

void generic_product_into(BinaryOp op, const Value& a, const Value& b, Value& out) noexcept {
  const auto& table = *blade_tables[static_cast<int>(op)];
  std::array<Mask, max_blades> ma, mb;
  const int na = masks_of(a.set, ma), nb = masks_of(b.set, mb);
  std::array<double, max_blades> dense{};
  BladeSet reached = 0;
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) {
      const BladeSum& s = table[ma[static_cast<std::size_t>(i)] * max_blades + mb[static_cast<std::size_t>(j)]];
      const double x = a.c[static_cast<std::size_t>(i)] * b.c[static_cast<std::size_t>(j)];
      for (int t = 0; t < s.count; ++t) {
        const auto& term = s.terms[static_cast<std::size_t>(t)];
        dense[term.blade] += term.weight * x;
        reached |= BladeSet{1} << term.blade;
      }
    }
  from_dense(reached, dense, out);
}

void product_into(BinaryOp op, const Value& a, const Value& b, Value& out) noexcept {
  if (a.type >= 0 && b.type >= 0) {
    const BinaryEntry& e = binary_entry(op, a.type, b.type);
    e.kernel(a.c.data(), b.c.data(), out.c.data());
    out.set = e.result;
    out.type = e.type;
    out.size = e.size;
    return;
  }
  generic_product_into(op, a, b, out);
}

Value product(BinaryOp op, const Value& a, const Value& b) noexcept {
  Value out;
  product_into(op, a, b, out);
  return out;
}

BladeSet result_set(BinaryOp op, BladeSet sa, BladeSet sb) noexcept {
  const int la = named_index_of(sa), lb = named_index_of(sb);
  if (la >= 0 && lb >= 0) return binary_entry(op, la, lb).result;
  const auto& table = *blade_tables[static_cast<int>(op)];
  BladeSet reached = 0;
  for (Mask x = 0; x < max_blades; ++x)
    if (contains(sa, x))
      for (Mask y = 0; y < max_blades; ++y)
        if (contains(sb, y)) {
          const BladeSum& s = table[x * max_blades + y];
          for (int t = 0; t < s.count; ++t) reached |= BladeSet{1} << s.terms[static_cast<std::size_t>(t)].blade;
        }
  return reached;
}

Value add(const Value& a, const Value& b, double s) noexcept {
  if (a.set == b.set) {
    Value r = a;
    for (std::size_t k = 0; k < a.size; ++k) r.c[k] = a.c[k] + s * b.c[k];
    return r;
  }
  std::array<double, max_blades> dense{};
  for (std::size_t k = 0, n = 0; n < max_blades; ++n) {
    const Mask m = detail::canonical_masks[n];
    if (contains(a.set, m)) dense[m] = a.c[k++];
  }
  for (std::size_t k = 0, n = 0; n < max_blades; ++n) {
    const Mask m = detail::canonical_masks[n];
    if (contains(b.set, m)) dense[m] += s * b.c[k++];
  }
  Value r;
  from_dense(a.set | b.set, dense, r);
  return r;
}

Value scale(const Value& a, double s) noexcept {
  Value r = a;
  for (std::size_t k = 0; k < a.size; ++k) r.c[k] = s * a.c[k];
  return r;
}

Value grade_part(const Value& a, unsigned grades) noexcept {
  const BladeSet keep = select_grades(a.set, grades);
  Value r = Value::zero(keep);
  for (std::size_t k = 0, n = 0; n < max_blades; ++n) {
    const Mask m = detail::canonical_masks[n];
    if (!contains(a.set, m)) continue;
    if (contains(keep, m)) r.c[static_cast<std::size_t>(index_in(keep, m))] = a.c[k];
    ++k;
  }
  return r;
}

}  // namespace versor::ga::runtime

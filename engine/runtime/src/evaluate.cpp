// The evaluation of one node of the language (see evaluate.hpp).
#include "evaluate.hpp"

// GCC 12 reports a false -Wrestrict inside std::string concatenation at -O3 (GCC bug 105651).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <algorithm>
#include <cmath>
#include <vector>

#include "versor/runtime/checked.hpp"
#include "versor/runtime/dispatch.hpp"
#include "versor/runtime/error.hpp"
#include "versor/runtime/evaluator.hpp"
#include "versor/runtime/registry.hpp"

namespace versor::runtime::detail {
namespace {

constexpr AlgebraId other_algebra(AlgebraId a) noexcept { return a == AlgebraId::cga ? AlgebraId::g3 : AlgebraId::cga; }

// "a G3 value (Vec) and a CGA value (Pnt)"
std::string two_algebras(const Value& a, const Value& b) {
  const auto one = [](const Value& v) {
    return std::string(v.algebra == AlgebraId::g3 ? "a G3" : "a CGA") + " value (" + type_name_of(v) + ")";
  };
  return one(a) + " and " + one(b);
}
constexpr const char* convert_hint = "convert one with cga(x) or g3(x)";

Error not_finite_result(std::string_view what) {
  return Error{"the result of '" + std::string(what) + "' is not finite (overflow)"};
}

// None of f's overloads takes these arguments in `algebra`: list the ones it has there (or, when it has
// none there, in the other algebra) and what it was given.
Error no_overload(const Function& f, const Value* args, std::size_t count, AlgebraId algebra, AlgebraId session) {
  const AlgebraId listed = f.available_in(algebra) ? algebra : other_algebra(algebra);
  std::vector<const Overload*> shown;
  for (const Overload& g : f.overloads)
    if (g.works_in(listed)) shown.push_back(&g);
  std::string takes;
  for (std::size_t k = 0; k < shown.size(); ++k) {
    if (k) takes += k + 1 == shown.size() ? " or " : ", ";
    takes += describe(*shown[k]);
  }
  const std::string name(f.name);
  if (listed == algebra)
    return Error{(name == "log" ? "log of a non-versor: '" : "'") + name + "' takes " + takes + "; given " +
                 describe(args, count)};
  if (std::all_of(args, args + count, [](const Value& v) { return v.is_scalar(); }))
    // All arguments are numbers: the session's algebra chose.
    return Error{"'" + name + "' is a function of " + std::string(algebra_name(listed)) +
                 "; the session's algebra is " + std::string(algebra_name(session))};
  return Error{"'" + name + "' is a function of " + std::string(algebra_name(listed)) + " values: it takes " + takes +
               "; given " + describe(args, count, true) + "; convert with " +
               (listed == AlgebraId::cga ? "cga(x)" : "g3(x)")};
}

}  // namespace

std::string operator_spelling(char op) {
  if (op == 'l') return "<=";
  return std::string(1, op);
}

Result<void> apply_unary(char op, const Value& a, Value& out) {
  switch (op) {
    case '-':
      out = scale(a, -1);
      break;
    case '~':
      unary_into(UnaryOp::reverse, a, out);
      break;
    default: {  // '!'
      Result<Value> inv = inverse_checked(a);
      if (!inv) return Error{"inverse of a non-invertible value: " + inv.error().message};
      out = *inv;
    }
  }
  if (!is_finite(out)) [[unlikely]]
    return not_finite_result(std::string_view(&op, 1));
  return {};
}

namespace {
// a op b of two numbers of one algebra (both on the scalar blade), without the blade tables: what the
// general path gives, sooner. False for a division by 0 (the general path says why).
bool apply_numbers(char op, const Value& a, const Value& b, Value& out) noexcept {
  const double x = a.c[0], y = b.c[0];
  double r;
  switch (op) {
    case '*':
    case '^':
    case 'l':
      r = x * y;  // of scalars every product is the product
      break;
    case '%':
      return false;  // 0, on the blades the general path gives
    case '+':
      r = x + y;
      break;
    case '-':
      r = x - y;
      break;
    default:
      if (y == 0) return false;
      r = x * (1 / y);  // as the general path scales by the inverse
  }
  out.assign(a);
  out.c[0] = r;
  return true;
}
}  // namespace

Result<void> apply_binary(char op, const Value& a, const Value& b, Value& out) {
  if (a.set == 1 && b.set == 1 && a.algebra == b.algebra && apply_numbers(op, a, b, out)) {
    if (!std::isfinite(out.c[0])) [[unlikely]]
      return not_finite_result(operator_spelling(op));
    return {};
  }
  if (!compatible(a, b)) [[unlikely]]
    return Error{"cannot combine " + two_algebras(a, b) + " with '" + operator_spelling(op) + "': " + convert_hint};
  switch (op) {
    case '*':
      product_into(BinaryOp::geometric, a, b, out);
      break;
    case '^':
      product_into(BinaryOp::outer, a, b, out);
      break;
    case 'l':
      product_into(BinaryOp::left_contraction, a, b, out);
      break;
    case '%':
      product_into(BinaryOp::commutator, a, b, out);
      break;
    case '+':
      out = add(a, b);
      break;
    case '-':
      out = add(a, b, -1);
      break;
    default: {  // '/'
      if (b.is_scalar()) {
        const double s = b.get(0);
        if (s == 0) return Error{"division by a non-invertible value: division by 0"};
        out = scale(a, 1 / s);
      } else {
        Result<Value> inv = inverse_checked(b);
        if (!inv) return Error{"division by a non-invertible value: " + inv.error().message};
        product_into(BinaryOp::geometric, a, *inv, out);
      }
    }
  }
  if (!is_finite(out)) [[unlikely]]
    return not_finite_result(operator_spelling(op));
  return {};
}

Result<void> apply_call(const Function& f, const Value* args, std::size_t count, AlgebraId session, Value& out) {
  if (count > max_params) [[unlikely]]
    return Error{"'" + std::string(f.name) + "' takes at most " + std::to_string(max_params) + " arguments"};
  for (std::size_t k = 1; k < count; ++k)
    for (std::size_t j = 0; j < k; ++j)
      if (!compatible(args[j], args[k])) [[unlikely]]
        return Error{"'" + std::string(f.name) + "' cannot combine " + two_algebras(args[j], args[k]) + ": " +
                     convert_hint};
  const AlgebraId algebra = call_algebra(args, count, session);
  const Overload* o = resolve(f, args, count, algebra);
  if (o == nullptr) [[unlikely]]
    return no_overload(f, args, count, algebra, session);
  Result<Value> r = o->body(std::span<const Value>(args, count));
  if (!r) [[unlikely]]
    return Error{std::string(f.name) + ": " + r.error().message};
  out.assign(*r);
  // A scalar result belongs to the call's algebra (generic functions build scalars of the default).
  if (out.is_scalar() && out.algebra != algebra) out = out.in(algebra);
  if (!is_finite(out)) [[unlikely]]
    return not_finite_result(f.name);
  return {};
}

Error unknown_name(std::string_view name, AlgebraId algebra, const Function* function,
                   std::span<const std::string_view> known) {
  const std::string n(name);
  if (constant(name, other_algebra(algebra)) != nullptr)
    return Error{"'" + n + "' is a constant of " + std::string(algebra_name(other_algebra(algebra))) +
                 "; the session's algebra is " + std::string(algebra_name(algebra))};
  if (function != nullptr) return Error{"'" + n + "' is a function: call it, as " + n + "(...)"};
  std::string message = "unknown name '" + n + "'";
  const std::string_view near = nearest_name(name, known.data(), known.size());
  if (!near.empty()) message += " (did you mean '" + std::string(near) + "'?)";
  return Error{std::move(message)};
}

Error unknown_function(std::string_view name, std::span<const std::string_view> known) {
  std::string message = "unknown function '" + std::string(name) + "'";
  const std::string_view near = nearest_name(name, known.data(), known.size());
  if (!near.empty()) message += " (did you mean '" + std::string(near) + "'?)";
  return Error{std::move(message)};
}

Error not_finite_value(std::string_view name) {
  return Error{"the value of '" + std::string(name) + "' is not finite"};
}

}  // namespace versor::runtime::detail

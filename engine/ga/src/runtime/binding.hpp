// Binding typed C++ functions (the garden's, the engine's) as overloads of the language (private).
//
//     overload([](const cga::Cir& c) { return Round::center(c); })
//         → params {Cir}, impl: converts the argument with Value::to<Cir set>, calls, converts back
//
// Parameter types: double (a number), a named CGA type, or Value (any). Return types: a CGA multivector
// type (named or not), double, Value, std::optional of those (empty: "has no finite result"), or
// Checked (a value or a message).
#pragma once

#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "versor/ga/runtime/functions.hpp"
#include "versor/ga/runtime/registry.hpp"

namespace versor::ga::runtime::binding {

// A result or the reason there is none.
struct Checked {
  Value value;
  std::string error;  // empty: ok
};

template <class T>
struct param;
template <>
struct param<double> {
  static constexpr std::int8_t code = param_number;
  static double get(const Value& v) noexcept { return v.get(0); }
};
template <>
struct param<Value> {
  static constexpr std::int8_t code = param_any;
  static const Value& get(const Value& v) noexcept { return v; }
};
template <BladeSet S>
struct param<MV<Algebra, S, double>> {
  static constexpr std::int8_t code = static_cast<std::int8_t>(named_index_of(S));
  static_assert(code >= 0, "versor: a bound parameter must be of a named type");
  static MV<Algebra, S, double> get(const Value& v) noexcept { return v.template to<S>(); }
};

inline bool deliver(double r, Value& out, std::string&) {
  out = Value::scalar(r);
  return true;
}
inline bool deliver(const Value& r, Value& out, std::string&) {
  out = r;
  return true;
}
inline bool deliver(const Checked& r, Value& out, std::string& why) {
  if (!r.error.empty()) {
    why = r.error;
    return false;
  }
  out = r.value;
  return true;
}
template <BladeSet S>
bool deliver(const MV<Algebra, S, double>& r, Value& out, std::string&) {
  out = Value::from(r);
  return true;
}
template <class T>
bool deliver(const std::optional<T>& r, Value& out, std::string& why) {
  if (!r) {
    why = "no finite result for this input (degenerate: zero weight, or at infinity)";
    return false;
  }
  return deliver(*r, out, why);
}

template <class F>
struct signature;
template <class R, class... A>
struct signature<R (*)(A...)> {
  using args = std::tuple<std::remove_cvref_t<A>...>;
};
template <class R, class... A>
struct signature<R (*)(A...) noexcept> {
  using args = std::tuple<std::remove_cvref_t<A>...>;
};

// Captureless lambdas are default-constructible (C++20): the thunk makes one and calls it.
template <class L>
bool call(const Value* v, Value& out, std::string& why) {
  using Args = typename signature<decltype(+L{})>::args;
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    return deliver(L{}(param<std::tuple_element_t<I, Args>>::get(v[I])...), out, why);
  }(std::make_index_sequence<std::tuple_size_v<Args>>{});
}

template <class L>
Overload overload(L) {
  using Args = typename signature<decltype(+L{})>::args;
  Overload o;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((o.params[I] = param<std::tuple_element_t<I, Args>>::code), ...);
  }(std::make_index_sequence<std::tuple_size_v<Args>>{});
  o.count = static_cast<std::uint8_t>(std::tuple_size_v<Args>);
  o.impl = &call<L>;
  return o;
}

// Registration of the function groups (functions.cpp collects them).
void add_algebra_functions(std::vector<Function>& out);
void add_constructor_functions(std::vector<Function>& out);
void add_garden_functions(std::vector<Function>& out);

}  // namespace versor::ga::runtime::binding

// What the compiled C++ blocks of the docs run with: a registry of the blocks (one function each, made
// by cpp_blocks_gen from README.md and docs/*.md) and the check of a value comment. A line that
// declares a variable and ends in a comment stating its value,
//
//     double r = Round::radius(k);                 // 1
//     Pnt c = Round::center(k);                    // point(0, 0, 0)
//     double d = Hyperbolic::distance(p, q);       // arcosh(…) ≈ 1.6807
//
// is followed by check(r, 1.0, …): numbers within 1e-9 (relative, 1e-5 for float), multivectors blade
// by blade likewise, "≈ 1.6807" within half a unit of the last digit written (≈ of a multivector:
// 1e-6), `nullopt` an empty optional. A comment whose value is not of the variable's kind (a number
// said of a multivector, as in "the plane z = 0") is prose and is not checked.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace versor::docs {

using BlockFn = void (*)();
struct BlockEntry {
  const char* page;
  int line;  // the line of the block's first line of code
  BlockFn run;
};

inline std::vector<BlockEntry>& blocks() {
  static std::vector<BlockEntry> all;
  return all;
}
inline int register_blocks(std::initializer_list<BlockEntry> entries) {
  blocks().insert(blocks().end(), entries.begin(), entries.end());
  return static_cast<int>(entries.size());
}

struct Tally {
  int checked = 0, failed = 0, left_out = 0;
};
inline Tally& tally() {
  static Tally t;
  return t;
}
// Blocks marked `<!-- not compiled: why -->`, counted so that docs_cpp can say how many.
inline int left_out(int n) { return tally().left_out += n; }

// A block that is a whole program: its main (renamed doc_main), with or without arguments.
template <class Main>
int run_main(Main main) {
  if constexpr (std::is_invocable_v<Main>) {
    return main();
  } else {
    static char name[] = "docs_cpp";
    static char* argv[] = {name, nullptr};
    return main(1, argv);
  }
}

struct Nullopt {};  // the comment `nullopt`

template <class T>
concept Multivector = requires(const T& x) {
  T::blades;
  T::size;
  x.c;
};

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

template <Multivector X>
[[nodiscard]] std::map<unsigned long long, double> coefficients(const X& x) {
  std::map<unsigned long long, double> m;
  for (std::size_t k = 0; k < X::size; ++k)
    m[static_cast<unsigned long long>(X::blades[k])] = static_cast<double>(x.c[k]);
  return m;
}

template <Multivector X>
[[nodiscard]] std::string describe(const X& x) {
  std::ostringstream s;
  s.precision(10);
  s << '{';
  bool first = true;
  for (const auto& [mask, v] : coefficients(x)) {
    s << (first ? "" : ", ") << "blade " << mask << ": " << v;
    first = false;
  }
  s << '}';
  return s.str();
}

inline void fail(const char* page, int line, const std::string& what) {
  ++tally().failed;
  std::fprintf(stderr, "%s:%d: %s\n", page, line, what.c_str());
}

// Whether a comment's value can be said of a variable: numbers of numbers, multivectors of
// multivectors (of any algebra's blades and scalar type), nullopt of optionals, and through an optional.
template <class V, class E>
constexpr bool comparable() {
  if constexpr (is_optional<V>::value)
    return std::is_same_v<E, Nullopt> || comparable<typename V::value_type, E>();
  else
    return (std::is_arithmetic_v<V> && std::is_arithmetic_v<E>) || (Multivector<V> && Multivector<E>);
}

// Checks `actual` against the comment's value; tolerance 0 means the default (1e-9 relative in double,
// 1e-5 in float; 1e-6 for an ≈ of a multivector). Pairs that are not comparable() are prose.
template <class A, class E>
void check(const A& actual, const E& expected, double tolerance, bool approximate, const char* page, int line,
           const char* comment) {
  using V = std::remove_cvref_t<A>;
  if constexpr (!comparable<V, E>()) {
    return;
  } else if constexpr (is_optional<V>::value) {
    if constexpr (std::is_same_v<E, Nullopt>) {
      ++tally().checked;
      if (actual.has_value()) fail(page, line, std::string("the comment says ") + comment + ", the value is set");
    } else if (!actual.has_value()) {
      ++tally().checked;
      fail(page, line, std::string("the comment says ") + comment + ", the optional is empty");
    } else {
      check(*actual, expected, tolerance, approximate, page, line, comment);
    }
  } else if constexpr (std::is_arithmetic_v<V>) {
    ++tally().checked;
    const double a = static_cast<double>(actual), e = static_cast<double>(expected);
    const double tol =
        tolerance > 0 ? tolerance : (std::is_same_v<V, float> ? 1e-5 : 1e-9) * std::max(1.0, std::abs(e));
    if (!(std::abs(a - e) <= tol)) {
      std::ostringstream s;
      s.precision(17);
      s << "the comment says " << comment << " (" << e << "), the value is " << a;
      fail(page, line, s.str());
    }
  } else {
    ++tally().checked;
    const auto a = coefficients(actual), e = coefficients(expected);
    double scale = 1, worst = 0;
    for (const auto& [mask, v] : e) scale = std::max(scale, std::abs(v));
    std::map<unsigned long long, double> all = a;
    for (const auto& [mask, v] : e) all[mask];
    for (const auto& [mask, unused] : all) {
      const double av = a.count(mask) ? a.at(mask) : 0.0, ev = e.count(mask) ? e.at(mask) : 0.0;
      worst = std::max(worst, std::abs(av - ev));
    }
    const bool single = std::is_same_v<typename V::value_type, float>;
    const double tol = tolerance > 0 ? tolerance : (approximate ? 1e-6 : single ? 1e-5 : 1e-9) * scale;
    if (!(worst <= tol))
      fail(page, line,
           std::string("the comment says ") + comment + " = " + describe(expected) + ", the value is " +
               describe(actual));
  }
}

}  // namespace versor::docs

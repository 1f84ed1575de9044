// Compiled expressions with host-bound names: a source compiled once against the names a host binds,
// then evaluated as often as the host likes (every frame) against the host's current values, with no
// allocation on the success path.
//
//     compile(source, names):  parse; resolve every name once — a local (assigned by an earlier statement
//                              of the source), a bound name (slot k = names[k]), or a constant of the
//                              algebra; an unknown name is an error now, with the nearest suggestion —;
//                              resolve every function (the built-ins, or a host's set); fold the
//                              operators whose operands are all constants
//     evaluate(values):        the value of the last statement with names[k] = values[k], or an Error
//                              placed in the source: a bound value or a result that is not finite
//                              (NaN, ±inf), a function's error, values of two algebras, ...
//
// The language is the session's (docs/expressions.md); the names a host binds are its own, typically
// dotted, `entity.feature` (a feature of an entity, a scalar) or `entity` (its current element).
//
//     const std::array<std::string_view, 2> names{"ball.speed", "wall.gain"};
//     Result<Expression> e = Expression::compile("ball.speed * 2 + wall.gain", names);
//     if (!e) report(format_error(source, e.error()));        // e.g. unknown name 'ball.sped' (did you mean ...)
//     std::array<Value, 2> values{Value::scalar(3), Value::scalar(0.5)};
//     Result<Value> v = e->evaluate(values);                 // each frame, with the current values
//
// An Expression is a value (copy it for another thread: evaluate writes its own scratch values, so one
// Expression is evaluated by one thread at a time); it keeps a copy of its source (for errors) and a
// pointer to its FunctionSet, which must outlive it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "versor/runtime/functions.hpp"
#include "versor/runtime/result.hpp"
#include "versor/runtime/value.hpp"

namespace versor::runtime {

class Expression {
 public:
  // Compiles source against the bound `names` (each a name of the language, not a constant's, each
  // once), in `algebra` (of numbers and constants), calling `functions`.
  [[nodiscard]] static Result<Expression> compile(std::string_view source, std::span<const std::string_view> names,
                                                  AlgebraId algebra = AlgebraId::cga,
                                                  const FunctionSet& functions = FunctionSet::builtins());

  // The value with names[k] = values[k] (values.size() == the number of bound names). Allocates
  // nothing unless it fails.
  [[nodiscard]] Result<Value> evaluate(std::span<const Value> values);
  // The same, written into out (a host's value, reused every frame: nothing copied twice).
  [[nodiscard]] Result<void> evaluate_into(std::span<const Value> values, Value& out);
  // The value as a number: an error when it is not a scalar.
  [[nodiscard]] Result<double> evaluate_number(std::span<const Value> values);

  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] const std::vector<Error>& warnings() const noexcept { return warnings_; }
  [[nodiscard]] std::size_t bound_count() const noexcept { return names_.size(); }
  // Whether the source reads bound name k (a host may skip updating the others).
  [[nodiscard]] bool reads(std::size_t k) const noexcept;

 private:
  // An operand: >= 0 a scratch value (a constant, or a step's result), < 0 the bound value -1 - ref.
  using Ref = int;
  struct Step {
    enum class Kind : std::uint8_t { unary, binary, call };
    Kind kind = Kind::unary;
    char op = 0;
    Ref left = 0, right = 0;                     // unary: left; binary: left, right
    const Function* function = nullptr;          // call
    std::uint32_t first_arg = 0, arg_count = 0;  // call: into arg_refs_
    int out = 0;                                 // the scratch value it writes
    SourceSpan span;                             // where its errors are placed
  };
  struct BoundRead {
    std::size_t slot;
    SourceSpan span;  // its first use
  };
  friend struct ExpressionCompiler;

  Expression() = default;
  [[nodiscard]] const Value& operand(Ref r, std::span<const Value> values) const noexcept {
    return r >= 0 ? scratch_[static_cast<std::size_t>(r)] : values[static_cast<std::size_t>(-1 - r)];
  }

  std::string source_;
  std::vector<std::string> names_;
  AlgebraId algebra_ = AlgebraId::cga;
  std::vector<Step> steps_;
  std::vector<Ref> arg_refs_;
  std::vector<Value> scratch_;
  std::vector<BoundRead> bound_reads_;
  Ref result_ = 0;
  SourceSpan result_span_;
  std::vector<Error> warnings_;
  std::array<Value, max_params> args_;  // a call's arguments, gathered (kept: nothing is built per call)
};

}  // namespace versor::runtime

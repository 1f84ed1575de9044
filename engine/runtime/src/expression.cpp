// Compiled expressions with host-bound names (see versor/runtime/expression.hpp).
#include "versor/runtime/expression.hpp"

// GCC 12 reports a false -Wrestrict inside std::string concatenation at -O3 (GCC bug 105651).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <algorithm>
#include <optional>
#include <utility>

#include "evaluate.hpp"
#include "versor/runtime/checked.hpp"
#include "versor/runtime/evaluator.hpp"
#include "versor/runtime/lexer.hpp"
#include "versor/runtime/parser.hpp"
#include "versor/runtime/registry.hpp"

namespace versor::runtime {

namespace {
SourceSpan span_of(const Node& n) noexcept { return {n.offset, n.length}; }
}  // namespace

// The compilation of one source: node by node, in the parser's order (operands before their node).
struct ExpressionCompiler {
  using Ref = Expression::Ref;
  using Step = Expression::Step;

  Expression& e;
  const FunctionSet& functions;
  const Program& program;
  std::vector<Ref> ref_of;                               // per node: where its value is
  std::vector<bool> folded;                              // per scratch value: known at compile time
  std::vector<std::pair<std::string_view, Ref>> locals;  // assigned by earlier statements

  Ref preset(const Value& v) {
    e.scratch_.push_back(v);
    folded.push_back(true);
    return static_cast<Ref>(e.scratch_.size() - 1);
  }
  Ref computed() {
    e.scratch_.emplace_back();
    folded.push_back(false);
    return static_cast<Ref>(e.scratch_.size() - 1);
  }
  bool is_constant(Ref r) const { return r >= 0 && folded[static_cast<std::size_t>(r)]; }

  // Every name the source could have meant: locals, bound names, constants, functions.
  std::vector<std::string_view> known_names() const {
    std::vector<std::string_view> names;
    for (const auto& [n, r] : locals) names.push_back(n);
    for (const std::string& n : e.names_) names.push_back(n);
    for (std::string_view c : constant_names(e.algebra_)) names.push_back(c);
    for (std::string_view f : functions.names_in(e.algebra_)) names.push_back(f);
    return names;
  }

  Result<Ref> name(const Node& n) {
    for (auto it = locals.rbegin(); it != locals.rend(); ++it)
      if (it->first == n.name) return it->second;
    for (std::size_t k = 0; k < e.names_.size(); ++k)
      if (e.names_[k] == n.name) {
        const bool seen = std::any_of(e.bound_reads_.begin(), e.bound_reads_.end(),
                                      [&](const Expression::BoundRead& b) { return b.slot == k; });
        if (!seen) e.bound_reads_.push_back({k, span_of(n)});
        return -1 - static_cast<Ref>(k);
      }
    if (const Value* c = constant(n.name, e.algebra_)) return preset(*c);
    return detail::unknown_name(n.name, e.algebra_, functions.find(n.name), known_names()).placed(span_of(n));
  }

  // A unary or binary operator: folded now when its operands are constants, else a step.
  Result<Ref> operation(const Node& n) {
    Step s;
    s.kind = n.kind == Node::Kind::unary ? Step::Kind::unary : Step::Kind::binary;
    s.op = n.op;
    s.left = ref_of[static_cast<std::size_t>(n.left)];
    s.right = n.kind == Node::Kind::binary ? ref_of[static_cast<std::size_t>(n.right)] : s.left;
    s.span = span_of(n);
    if (is_constant(s.left) && is_constant(s.right)) {
      Value out;
      const Value& a = e.scratch_[static_cast<std::size_t>(s.left)];
      const Value& b = e.scratch_[static_cast<std::size_t>(s.right)];
      Result<void> r =
          s.kind == Step::Kind::unary ? detail::apply_unary(s.op, a, out) : detail::apply_binary(s.op, a, b, out);
      if (!r) return std::move(r).error().placed(s.span);
      return preset(out);
    }
    s.out = computed();
    e.steps_.push_back(s);
    return s.out;
  }

  // A call: the function is resolved now, the overload at evaluation (it depends on the arguments'
  // types); calls are not folded (a host's function may read the host's state).
  Result<Ref> call(const Node& n) {
    const Function* f = functions.find(n.name);
    if (f == nullptr) return detail::unknown_function(n.name, functions.names_in(e.algebra_)).placed(span_of(n));
    if (static_cast<std::size_t>(n.arg_count) > max_params)
      return Error{"'" + f->name + "' takes at most " + std::to_string(max_params) + " arguments", span_of(n)};
    Step s;
    s.kind = Step::Kind::call;
    s.function = f;
    s.first_arg = static_cast<std::uint32_t>(e.arg_refs_.size());
    s.arg_count = static_cast<std::uint32_t>(n.arg_count);
    for (int k = 0; k < n.arg_count; ++k)
      e.arg_refs_.push_back(ref_of[static_cast<std::size_t>(program.args[static_cast<std::size_t>(n.first_arg + k)])]);
    s.span = span_of(n);
    s.out = computed();
    e.steps_.push_back(s);
    return s.out;
  }

  Result<void> statement(const Statement& st, int first) {
    for (int i = first; i <= st.expr; ++i) {
      const Node& n = program.nodes[static_cast<std::size_t>(i)];
      Result<Ref> r = n.kind == Node::Kind::number ? Result<Ref>(preset(Value::scalar(n.number, e.algebra_)))
                      : n.kind == Node::Kind::name ? name(n)
                      : n.kind == Node::Kind::call ? call(n)
                                                   : operation(n);
      if (!r) return std::move(r).error();
      ref_of[static_cast<std::size_t>(i)] = *r;
    }
    if (st.target.empty()) return {};
    const SourceSpan target{st.target_offset, st.target.size()};
    const std::string t(st.target);
    if (constant(st.target, e.algebra_) != nullptr) return Error{"cannot assign to the constant '" + t + "'", target};
    if (functions.find(st.target) != nullptr) return Error{"cannot assign to '" + t + "': it is a function", target};
    if (std::find(e.names_.begin(), e.names_.end(), st.target) != e.names_.end())
      return Error{"cannot assign to the bound name '" + t + "': the host sets it", target};
    locals.emplace_back(st.target, ref_of[static_cast<std::size_t>(st.expr)]);
    return {};
  }
};

Result<Expression> Expression::compile(std::string_view source, std::span<const std::string_view> names,
                                       AlgebraId algebra, const FunctionSet& functions) {
  Expression e;
  e.source_ = std::string(source);
  e.algebra_ = algebra;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string n(names[k]);
    if (!is_name(names[k])) return Error{"the bound name '" + n + "' is not a name of the language"};
    if (constant(names[k], algebra) != nullptr)
      return Error{"the bound name '" + n + "' is a constant of the language"};
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(k), names[k]) !=
        names.begin() + static_cast<std::ptrdiff_t>(k))
      return Error{"the name '" + n + "' is bound twice"};
    e.names_.push_back(n);
  }
  Program program;
  if (Result<void> parsed = parse(e.source_, program); !parsed) return std::move(parsed).error();
  e.warnings_ = program.warnings;
  ExpressionCompiler c{e, functions, program, std::vector<Ref>(program.nodes.size(), 0), {}, {}};
  int first = 0;
  for (const Statement& st : program.statements) {
    if (Result<void> r = c.statement(st, first); !r) return std::move(r).error();
    first = st.expr + 1;
  }
  const Node& last = program.nodes[static_cast<std::size_t>(program.statements.back().expr)];
  e.result_ = c.ref_of[static_cast<std::size_t>(program.statements.back().expr)];
  e.result_span_ = span_of(last);
  return e;
}

bool Expression::reads(std::size_t k) const noexcept {
  return std::any_of(bound_reads_.begin(), bound_reads_.end(), [&](const BoundRead& b) { return b.slot == k; });
}

Result<Value> Expression::evaluate(std::span<const Value> values) {
  Value v;
  if (Result<void> r = evaluate_into(values, v); !r) return std::move(r).error();
  return v;
}

Result<void> Expression::evaluate_into(std::span<const Value> values, Value& result) {
  if (values.size() != names_.size()) [[unlikely]]
    return Error{"the expression binds " + std::to_string(names_.size()) + " names; given " +
                 std::to_string(values.size()) + " values"};
  for (const BoundRead& b : bound_reads_)
    if (!is_finite(values[b.slot])) [[unlikely]]
      return detail::not_finite_value(names_[b.slot]).placed(b.span);
  for (const Step& s : steps_) {
    Value& out = scratch_[static_cast<std::size_t>(s.out)];
    Result<void> r;
    switch (s.kind) {
      case Step::Kind::unary:
        r = detail::apply_unary(s.op, operand(s.left, values), out);
        break;
      case Step::Kind::binary:
        r = detail::apply_binary(s.op, operand(s.left, values), operand(s.right, values), out);
        break;
      case Step::Kind::call:
        for (std::uint32_t k = 0; k < s.arg_count; ++k) args_[k].assign(operand(arg_refs_[s.first_arg + k], values));
        r = detail::apply_call(*s.function, args_.data(), s.arg_count, algebra_, out);
        break;
    }
    if (!r) [[unlikely]]
      return std::move(r).error().placed(s.span);
  }
  result.assign(operand(result_, values));
  return {};
}

Result<double> Expression::evaluate_number(std::span<const Value> values) {
  Result<Value> v = evaluate(values);
  if (!v) return std::move(v).error();
  if (!v->is_scalar()) return Error{"the value is a " + type_name_of(*v) + ", not a number", result_span_};
  return v->get(0);
}

}  // namespace versor::runtime

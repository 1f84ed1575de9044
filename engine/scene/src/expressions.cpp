// The Scene's expressions (expressions.hpp) on the run-time layer's compiled Expression: each compiled
// against only the declared names its source mentions, so that a scene of thousands of names compiles
// each expression against a handful and evaluates it from a small copy of their current values.
#include "expressions.hpp"

#include <algorithm>
#include <unordered_map>
#include <versor/runtime/error.hpp>
#include <versor/runtime/evaluator.hpp>
#include <versor/runtime/expression.hpp>
#include <versor/runtime/lexer.hpp>

namespace versor::scene::detail {

struct Expressions::Impl {
  struct Compiled {
    std::optional<rt::Expression> expression;
    std::vector<int> slots;         // the declared names it reads, in its bound order
    std::vector<rt::Value> inputs;  // their values, gathered before each evaluation
    int alias = -1;                 // the source is exactly this one name
  };
  std::vector<std::string> names;
  std::unordered_map<std::string, int> index;
  std::vector<rt::Value> values;
  std::vector<bool> used;
  std::vector<Compiled> compiled;
  const rt::FunctionSet* functions = &rt::FunctionSet::builtins();
};

Expressions::Expressions() : impl_(std::make_unique<Impl>()) {}
Expressions::~Expressions() = default;

void Expressions::use_functions(const rt::FunctionSet& functions) { impl_->functions = &functions; }

int Expressions::declare(std::string name) {
  const int i = static_cast<int>(impl_->names.size());
  impl_->index.emplace(name, i);
  impl_->names.push_back(std::move(name));
  impl_->values.emplace_back();
  impl_->used.push_back(false);
  return i;
}

std::optional<int> Expressions::find(std::string_view name) const {
  const auto it = impl_->index.find(std::string(name));
  if (it == impl_->index.end()) return std::nullopt;
  return it->second;
}

const std::string& Expressions::name(int i) const { return impl_->names[static_cast<std::size_t>(i)]; }
int Expressions::declared() const noexcept { return static_cast<int>(impl_->names.size()); }

std::optional<int> Expressions::compile(std::string_view source, ExpressionError& error) {
  Impl::Compiled c;
  // the declared names the source mentions (a lexing error is the compiler's to report)
  std::vector<std::string_view> bound;
  rt::Lexer lex(source);
  for (rt::Token t = lex.next(); t.kind != rt::Token::Kind::end && t.kind != rt::Token::Kind::invalid; t = lex.next()) {
    if (t.kind != rt::Token::Kind::name) continue;
    const auto it = impl_->index.find(std::string(t.text));
    if (it == impl_->index.end() || std::find(c.slots.begin(), c.slots.end(), it->second) != c.slots.end()) continue;
    c.slots.push_back(it->second);
    bound.push_back(impl_->names[static_cast<std::size_t>(it->second)]);
  }
  rt::Result<rt::Expression> e = rt::Expression::compile(source, bound, rt::AlgebraId::cga, *impl_->functions);
  if (!e) {
    rt::Error err = e.error();
    const rt::SourceSpan where = err.where.value_or(rt::SourceSpan{0, source.size()});
    std::string message = err.message;
    // an unknown name: suggest among every declared name, not only those the source mentions
    const std::string_view unknown = "unknown name '";
    if (message.starts_with(unknown) && where.offset + where.length <= source.size()) {
      const std::string_view name = source.substr(where.offset, where.length);
      std::vector<std::string_view> candidates(impl_->names.begin(), impl_->names.end());
      for (const std::string_view k : rt::constant_names(rt::AlgebraId::cga)) candidates.push_back(k);
      for (const std::string_view f : impl_->functions->names_in(rt::AlgebraId::cga)) candidates.push_back(f);
      message = "unknown name '" + std::string(name) + "'";
      const std::string_view near = rt::nearest_name(name, candidates.data(), candidates.size());
      if (!near.empty()) message += " (did you mean '" + std::string(near) + "'?)";
    }
    error = {message, where.offset, where.length};
    return std::nullopt;
  }
  c.expression.emplace(std::move(*e));
  c.inputs.resize(c.slots.size());
  // an alias: the source is one declared name and nothing else (spaces aside)
  const std::size_t a = source.find_first_not_of(" \t"), b = source.find_last_not_of(" \t");
  if (c.slots.size() == 1 && a != std::string_view::npos &&
      source.substr(a, b - a + 1) == impl_->names[static_cast<std::size_t>(c.slots[0])])
    c.alias = c.slots[0];
  for (int r : c.slots) impl_->used[static_cast<std::size_t>(r)] = true;
  impl_->compiled.push_back(std::move(c));
  return static_cast<int>(impl_->compiled.size()) - 1;
}

bool Expressions::used(int i) const noexcept { return impl_->used[static_cast<std::size_t>(i)]; }
rt::Value& Expressions::value(int i) noexcept { return impl_->values[static_cast<std::size_t>(i)]; }
const std::vector<int>& Expressions::reads(int id) const noexcept {
  return impl_->compiled[static_cast<std::size_t>(id)].slots;
}
int Expressions::alias_of(int id) const noexcept { return impl_->compiled[static_cast<std::size_t>(id)].alias; }

bool Expressions::evaluate(int id, rt::Value& out, std::string& why) {
  Impl::Compiled& c = impl_->compiled[static_cast<std::size_t>(id)];
  if (c.alias >= 0) {
    out.assign(impl_->values[static_cast<std::size_t>(c.alias)]);
    return true;
  }
  for (std::size_t k = 0; k < c.slots.size(); ++k)
    c.inputs[k].assign(impl_->values[static_cast<std::size_t>(c.slots[k])]);
  if (rt::Result<void> r = c.expression->evaluate_into(c.inputs, out); !r) {
    why = r.error().message;
    return false;
  }
  return true;
}

}  // namespace versor::scene::detail

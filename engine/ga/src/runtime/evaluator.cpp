// The evaluator of the expression language (see versor/ga/runtime/evaluator.hpp).
#include "versor/ga/runtime/evaluator.hpp"

// GCC 12 reports a false -Wrestrict inside std::string concatenation at -O3 (GCC bug 105651).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <algorithm>
#include <array>
#include <cmath>

#include "versor/ga/runtime/checked.hpp"
#include "versor/ga/runtime/dispatch.hpp"
#include "versor/ga/runtime/functions.hpp"
#include "versor/ga/runtime/registry.hpp"

namespace versor::ga::runtime {
namespace {

struct NamedConstant {
  std::string_view name;
  Value value;
};
const std::array<NamedConstant, 9>& constants() {
  static const std::array<NamedConstant, 9> table{{
      {"e1", Value::blade(1)},
      {"e2", Value::blade(2)},
      {"e3", Value::blade(4)},
      {"no", Value::blade(8)},
      {"ni", Value::blade(16)},
      {"E", Value::blade(24)},
      {"I", Value::blade(31)},
      {"I3", Value::blade(7)},
      {"pi", Value::scalar(3.14159265358979323846)},
  }};
  return table;
}

Error at(const Node& n, std::string message) { return {std::move(message), n.offset, n.length}; }

}  // namespace

const Value* constant(std::string_view name) noexcept {
  for (const auto& c : constants())
    if (c.name == name) return &c.value;
  return nullptr;
}

Session::Session() {
  values_.reserve(64);
  pending_.reserve(8);
}

void Session::set(std::string_view name, const Value& v) {
  for (auto& [n, value] : variables_)
    if (n == name) {
      value = v;
      return;
    }
  variables_.emplace_back(std::string(name), v);
}

const Value* Session::get(std::string_view name) const noexcept {
  for (auto it = pending_.rbegin(); it != pending_.rend(); ++it)
    if (it->first == name) return &it->second;
  for (const auto& [n, value] : variables_)
    if (n == name) return &value;
  return nullptr;
}

std::vector<std::string_view> Session::known_names() const {
  std::vector<std::string_view> names;
  for (const auto& c : constants()) names.push_back(c.name);
  for (const auto& [n, v] : variables_) names.push_back(n);
  for (const auto& [n, v] : pending_) names.push_back(n);
  for (const auto& f : functions()) names.push_back(f.name);
  return names;
}

bool Session::run(std::string_view source, Value& result, Error& error) {
  pending_.clear();
  if (!parse(source, program_, error)) return false;
  values_.resize(program_.nodes.size());
  int first = 0;
  for (const Statement& st : program_.statements) {
    if (!evaluate_statement(st, first, result, error)) {
      pending_.clear();
      return false;
    }
    first = st.expr + 1;
  }
  for (auto& [n, v] : pending_) set(n, v);
  pending_.clear();
  return true;
}

bool Session::evaluate_statement(const Statement& st, int first, Value& result, Error& error) {
  for (int i = first; i <= st.expr; ++i)
    if (!evaluate_node(i, error)) return false;
  result = values_[static_cast<std::size_t>(st.expr)];
  if (!st.target.empty()) {
    if (constant(st.target) != nullptr) {
      error = {"cannot assign to the constant '" + std::string(st.target) + "'", st.target_offset, st.target.size()};
      return false;
    }
    if (find_function(st.target) != nullptr) {
      error = {"cannot assign to '" + std::string(st.target) + "': it is a function", st.target_offset,
               st.target.size()};
      return false;
    }
    for (auto& [n, v] : pending_)
      if (n == st.target) {
        v = result;
        return true;
      }
    pending_.emplace_back(std::string(st.target), result);
  }
  return true;
}

bool Session::evaluate_node(int index, Error& error) {
  const Node& n = program_.nodes[static_cast<std::size_t>(index)];
  Value& out = values_[static_cast<std::size_t>(index)];
  const auto value_of = [&](int i) -> const Value& { return values_[static_cast<std::size_t>(i)]; };
  switch (n.kind) {
    case Node::Kind::number: out = Value::scalar(n.number); return true;
    case Node::Kind::name: {
      if (const Value* v = get(n.name)) {
        out = *v;
        return true;
      }
      if (const Value* c = constant(n.name)) {
        out = *c;
        return true;
      }
      std::string msg = "unknown name '" + std::string(n.name) + "'";
      if (find_function(n.name) != nullptr) {
        msg = "'" + std::string(n.name) + "' is a function: call it, as " + std::string(n.name) + "(...)";
      } else {
        const auto names = known_names();
        const std::string_view near = nearest_name(n.name, names.data(), names.size());
        if (!near.empty()) msg += " (did you mean '" + std::string(near) + "'?)";
      }
      error = at(n, std::move(msg));
      return false;
    }
    case Node::Kind::call: {
      const Function* f = find_function(n.name);
      if (f == nullptr) {
        std::string msg = "unknown function '" + std::string(n.name) + "'";
        std::vector<std::string_view> names;
        for (const auto& g : functions()) names.push_back(g.name);
        const std::string_view near = nearest_name(n.name, names.data(), names.size());
        if (!near.empty()) msg += " (did you mean '" + std::string(near) + "'?)";
        error = at(n, std::move(msg));
        return false;
      }
      std::array<Value, max_params> args;
      const std::size_t count = static_cast<std::size_t>(n.arg_count);
      if (count > max_params) {
        error = at(n, "'" + std::string(n.name) + "' takes at most " + std::to_string(max_params) + " arguments");
        return false;
      }
      for (std::size_t k = 0; k < count; ++k)
        args[k] = value_of(program_.args[static_cast<std::size_t>(n.first_arg) + k]);
      const Overload* o = resolve(*f, args.data(), count);
      if (o == nullptr) {
        std::string takes;
        for (std::size_t k = 0; k < f->overloads.size(); ++k) {
          if (k) takes += k + 1 == f->overloads.size() ? " or " : ", ";
          takes += describe(f->overloads[k]);
        }
        std::string msg = (n.name == "log" ? "log of a non-versor: '" : "'") + std::string(n.name) + "' takes " +
                          takes + "; given " + describe(args.data(), count);
        error = at(n, std::move(msg));
        return false;
      }
      why_.clear();
      if (!o->impl(args.data(), out, why_)) {
        error = at(n, std::string(n.name) + ": " + why_);
        return false;
      }
      break;
    }
    case Node::Kind::unary: {
      const Value& a = value_of(n.left);
      switch (n.op) {
        case '-': out = scale(a, -1); break;
        case '~': unary_into(UnaryOp::reverse, a, out); break;
        default: {
          why_.clear();
          if (!inverse_checked(a, out, why_)) {
            error = at(n, "inverse of a non-invertible value: " + why_);
            return false;
          }
        }
      }
      break;
    }
    case Node::Kind::binary: {
      const Value& a = value_of(n.left);
      const Value& b = value_of(n.right);
      switch (n.op) {
        case '*': product_into(BinaryOp::geometric, a, b, out); break;
        case '^': product_into(BinaryOp::outer, a, b, out); break;
        case 'l': product_into(BinaryOp::left_contraction, a, b, out); break;
        case '%': product_into(BinaryOp::commutator, a, b, out); break;
        case '+': out = add(a, b); break;
        case '-': out = add(a, b, -1); break;
        default: {  // '/'
          if ((b.set & ~BladeSet{1}) == 0) {
            const double s = b.get(0);
            if (s == 0) {
              error = at(n, "division by a non-invertible value: division by 0");
              return false;
            }
            out = scale(a, 1 / s);
          } else {
            Value inv;
            why_.clear();
            if (!inverse_checked(b, inv, why_)) {
              error = at(n, "division by a non-invertible value: " + why_);
              return false;
            }
            product_into(BinaryOp::geometric, a, inv, out);
          }
        }
      }
      break;
    }
  }
  if (!is_finite(out)) {
    error = at(n, "the result is not finite (overflow)");
    return false;
  }
  return true;
}

}  // namespace versor::ga::runtime

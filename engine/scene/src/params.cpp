// The parameter table (params.hpp).
#include "versor/scene/params.hpp"

#include <algorithm>
#include <cmath>

namespace versor::scene {

namespace {
double fit(const Param& p, double v) noexcept {
  v = std::clamp(v, p.min, p.max);
  return p.integer ? std::round(v) : v;
}
}  // namespace

int ParamTable::add(Param p) {
  p.value = fit(p, p.value);
  p.declared = p.value;
  const int i = static_cast<int>(params_.size());
  index_.emplace(p.name, i);
  slots_.push_back({p.value, p.min, p.max, p.integer});
  params_.push_back(std::move(p));
  return i;
}

Param ParamTable::operator[](int i) const {
  Param p = params_[static_cast<std::size_t>(i)];
  p.value = get(i);
  return p;
}

std::vector<Param> ParamTable::all() const {
  std::vector<Param> out;
  out.reserve(params_.size());
  for (int i = 0; i < size(); ++i) out.push_back((*this)[i]);
  return out;
}

std::optional<int> ParamTable::find(std::string_view name) const {
  const auto it = index_.find(std::string(name));
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string_view> ParamTable::names() const {
  std::vector<std::string_view> out;
  out.reserve(params_.size());
  for (const auto& p : params_) out.push_back(p.name);
  return out;
}

}  // namespace versor::scene

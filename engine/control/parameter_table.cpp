#include "control/parameter_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/suggest.hpp"

namespace divesim::control {

void ParameterTable::add(std::string name, std::string unit, std::string description, double min, double max,
                         double* value, ParamKind kind) {
  if (contains(name)) throw std::logic_error(owner_ + ": parameter '" + name + "' declared twice");
  if (!(min <= max) || !(*value >= min && *value <= max))
    throw std::logic_error(owner_ + ": default of parameter '" + name + "' is outside its range");
  entries_.push_back(
      {ParamInfo{std::move(name), std::move(unit), std::move(description), min, max, kind}, value});
}

std::vector<ParamInfo> ParameterTable::infos() const {
  std::vector<ParamInfo> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.info);
  return out;
}

bool ParameterTable::contains(std::string_view name) const {
  for (const auto& e : entries_)
    if (e.info.name == name) return true;
  return false;
}

const ParameterTable::Entry& ParameterTable::find(std::string_view name) const {
  for (const auto& e : entries_)
    if (e.info.name == name) return e;
  std::vector<std::string> names;
  for (const auto& e : entries_) names.push_back(e.info.name);
  const std::string message =
      owner_ + ": unknown parameter '" + std::string(name) + "'" + common::did_you_mean(name, names);
  throw std::invalid_argument(message);
}

double ParameterTable::get(std::string_view name) const {
  return *find(name).value;
}

void ParameterTable::set(std::string_view name, double value) {
  const Entry& e = find(name);
  const auto fail = [&](const std::string& why) {
    std::ostringstream s;
    s << owner_ << ": parameter '" << e.info.name << "' = " << value << " " << why << " [" << e.info.min
      << ", " << e.info.max << "]";
    if (!e.info.unit.empty() && e.info.unit != "-") s << " " << e.info.unit;
    throw std::invalid_argument(s.str());
  };
  if (!std::isfinite(value)) fail("is not a finite number; expected a value in");
  if (value < e.info.min || value > e.info.max) fail("is outside its range");
  if (e.info.kind == ParamKind::Integer && value != std::round(value)) fail("must be a whole number in");
  if (e.info.kind == ParamKind::Flag && value != 0.0 && value != 1.0) fail("is a flag: expected 0 or 1 in");
  *e.value = value;
}

void SignalTable::explain(std::initializer_list<std::string_view> names) {
  for (std::string_view name : names) {
    auto it =
        std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.info.name == name; });
    if (it == entries_.end()) throw std::logic_error("explain: no signal '" + std::string(name) + "'");
    it->info.explains = true;
  }
}

void SignalTable::flag(std::string_view name) {
  auto it =
      std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.info.name == name; });
  if (it == entries_.end()) throw std::logic_error("flag: no signal '" + std::string(name) + "'");
  it->info.flag = true;
}

void SignalTable::add(std::string name, std::string unit, std::string description, const double* value) {
  for (const auto& e : entries_)
    if (e.info.name == name) throw std::logic_error("signal '" + name + "' declared twice");
  entries_.push_back({SignalInfo{std::move(name), std::move(unit), std::move(description)}, value});
}

std::vector<SignalInfo> SignalTable::infos() const {
  std::vector<SignalInfo> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.info);
  return out;
}

void SignalTable::values(std::span<double> out) const {
  if (out.size() != entries_.size())
    throw std::invalid_argument("signal_values: expected a span of " + std::to_string(entries_.size()) +
                                " values, got " + std::to_string(out.size()));
  for (std::size_t i = 0; i < entries_.size(); ++i) out[i] = *entries_[i].value;
}

}  // namespace divesim::control

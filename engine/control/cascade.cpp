#include "control/cascade.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/suggest.hpp"

namespace divesim::control {
namespace {
constexpr std::string_view kOuter = "outer.";
constexpr std::string_view kInner = "inner.";
}  // namespace

Cascade::Cascade(std::string name, ControllerPtr outer, ControllerPtr inner)
    : name_(std::move(name)), outer_(std::move(outer)), inner_(std::move(inner)) {
  if (!outer_ || !inner_)
    throw std::invalid_argument("cascade '" + name_ + "' needs an outer and an inner controller");
  outer_signal_count_ = outer_->signals().size();
  inner_signal_count_ = inner_->signals().size();
}

void Cascade::reset() {
  outer_->reset();
  inner_->reset();
}

Output Cascade::update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) {
  const Output outer = outer_->update(m, ref, fb, dt);
  Reference inner_ref = ref;
  inner_ref.theta = outer.theta_cmd;
  const Output inner = inner_->update(m, inner_ref, fb, dt);
  Output out;
  out.stern = inner.stern;
  out.theta_cmd = outer.theta_cmd;
  return out;
}

std::vector<ParamInfo> Cascade::parameters() const {
  std::vector<ParamInfo> out;
  for (auto [prefix, child] : {std::pair{kOuter, outer_.get()}, std::pair{kInner, inner_.get()}})
    for (auto info : child->parameters()) {
      info.name.insert(0, prefix);
      out.push_back(std::move(info));
    }
  return out;
}

std::pair<Controller*, std::string_view> Cascade::route(std::string_view param) const {
  std::vector<std::string> names;
  for (const auto& info : parameters()) {
    if (info.name == param) {
      if (param.starts_with(kOuter)) return {outer_.get(), param.substr(kOuter.size())};
      return {inner_.get(), param.substr(kInner.size())};
    }
    names.push_back(info.name);
  }
  std::string hint = common::did_you_mean(param, names);
  if (hint.empty()) {
    // A child's parameter written without its prefix ("gamma" for "inner.gamma", or a typo of it) is
    // matched on the name after the prefix, and the fix suggested is the prefixed name.
    std::vector<std::string> unprefixed;
    for (const auto& n : names) unprefixed.push_back(n.substr(n.find('.') + 1));
    if (const auto best = common::closest_match(param, unprefixed)) {
      const auto at = std::find(unprefixed.begin(), unprefixed.end(), *best) - unprefixed.begin();
      hint = common::suggestion(names[static_cast<std::size_t>(at)]);
    }
  }
  throw std::invalid_argument(name_ + ": unknown parameter '" + std::string(param) +
                              "' (cascade parameters start with 'outer.' or 'inner.')" + hint);
}

double Cascade::get(std::string_view param) const {
  auto [child, local] = route(param);
  return child->get(local);
}

void Cascade::set(std::string_view param, double value) {
  auto [child, local] = route(param);
  try {
    child->set(local, value);
  } catch (const std::invalid_argument& e) {
    // The child names itself and the unprefixed parameter; say which loop of which cascade it is.
    throw std::invalid_argument(name_ + " (" + std::string(param.substr(0, param.find('.'))) +
                                " loop): " + e.what());
  }
}

std::vector<SignalInfo> Cascade::signals() const {
  std::vector<SignalInfo> out;
  for (auto [prefix, child] : {std::pair{kOuter, outer_.get()}, std::pair{kInner, inner_.get()}})
    for (auto info : child->signals()) {
      info.name.insert(0, prefix);
      out.push_back(std::move(info));
    }
  return out;
}

void Cascade::signal_values(std::span<double> out) const {
  if (out.size() != outer_signal_count_ + inner_signal_count_)
    throw std::invalid_argument(name_ + ": signal_values expects " +
                                std::to_string(outer_signal_count_ + inner_signal_count_) + " values, got " +
                                std::to_string(out.size()));
  outer_->signal_values(out.first(outer_signal_count_));
  inner_->signal_values(out.subspan(outer_signal_count_));
}

}  // namespace divesim::control

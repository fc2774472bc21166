// A cascade is a composition, not a special controller (design.md §4): an outer loop that turns the
// depth reference into a pitch command, and an inner loop that turns that pitch command into the
// stern plane. Parameters and signals are the children's, prefixed "outer." and "inner."; both see
// the same measurement and actuator feedback (so each can stop adapting or integrating while the
// stern plane is saturated).
#pragma once

#include "control/controller.hpp"

namespace divesim::control {

class Cascade final : public Controller {
 public:
  // name: the registry name of the composition (e.g. "fuzzy_mrac"). Throws std::invalid_argument
  // when either child is null.
  Cascade(std::string name, ControllerPtr outer, ControllerPtr inner);

  std::string_view name() const override { return name_; }
  void reset() override;
  // The outer loop's theta_cmd becomes the inner loop's Reference::theta; the result carries the
  // inner loop's stern command and the outer loop's pitch command.
  Output update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) override;

  std::vector<ParamInfo> parameters() const override;
  double get(std::string_view param) const override;
  void set(std::string_view param, double value) override;
  std::vector<SignalInfo> signals() const override;
  void signal_values(std::span<double> out) const override;

  const Controller& outer() const { return *outer_; }
  const Controller& inner() const { return *inner_; }

 private:
  // The child a prefixed name addresses and the name without its prefix; throws for anything else.
  std::pair<Controller*, std::string_view> route(std::string_view param) const;

  std::string name_;
  ControllerPtr outer_, inner_;
  std::size_t outer_signal_count_, inner_signal_count_;  // fixed once the children exist
};

}  // namespace divesim::control

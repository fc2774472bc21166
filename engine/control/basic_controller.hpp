// Shared plumbing of the single (non-composite) controllers: the registry name and the parameter and
// signal tables behind Controller's by-name interface. A derived controller declares its parameters
// and signals in its constructor and implements reset() and update().
#pragma once

#include <string>

#include "control/controller.hpp"
#include "control/parameter_table.hpp"

namespace divesim::control {

class BasicController : public Controller {
 public:
  BasicController(const BasicController&) = delete;
  BasicController& operator=(const BasicController&) = delete;

  std::string_view name() const override { return name_; }
  std::vector<ParamInfo> parameters() const override { return params_.infos(); }
  double get(std::string_view param) const override { return params_.get(param); }
  // Parameters take effect at the next update(); initial values (e.g. vartheta1_0) at the next reset().
  void set(std::string_view param, double value) override {
    params_.set(param, value);
    parameters_changed();
  }
  std::vector<SignalInfo> signals() const override { return signals_.infos(); }
  void signal_values(std::span<double> out) const override { signals_.values(out); }

 protected:
  explicit BasicController(std::string name) : name_(name), params_(std::move(name)) {}
  ~BasicController() override = default;

  // Recomputes quantities derived from parameters (e.g. the Lyapunov matrix P from omega_m).
  virtual void parameters_changed() {}

  ParameterTable& params() { return params_; }
  SignalTable& signal_table() { return signals_; }

 private:
  std::string name_;
  ParameterTable params_;
  SignalTable signals_;
};

}  // namespace divesim::control

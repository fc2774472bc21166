// The cascade PID's inner loop on its own (PitchPidLaw): a non-adaptive pitch controller that reads
// Reference::theta and fills Output::stern, so it can sit under any outer loop ("fuzzy_pid") as the
// baseline the adaptive inner loops are compared with.
#pragma once

#include "control/basic_controller.hpp"
#include "control/pitch_command_limit.hpp"
#include "control/pitch_pid_law.hpp"

namespace divesim::control {

class PitchPid final : public BasicController {
 public:
  PitchPid();
  void reset() override;
  Output update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) override;

 private:
  PitchCommandLimit command_limit_;
  PitchPidLaw law_;
  double theta_c_ = 0, delta_s_ = 0;
};

}  // namespace divesim::control

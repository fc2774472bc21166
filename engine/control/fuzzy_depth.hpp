// Mamdani fuzzy depth controller (outer loop) of the thesis' ch. 3.6 in the corrected form of
// model.md §3b. The rule base and the membership functions live in an FLL file
// (assets/fuzzy/depth_fuzzy.fll, fuzzylite's format) so they can be edited without recompiling;
// fuzzylite is hidden behind a pimpl so the rest of the project never includes it.
//
//   inputs   e = clip((z_d - z)/E, -1, 1),  edot = clip((dz_d/dt - dz/dt)/Edot, -1, 1)
//   output   theta_d = -Theta * y,  y = centroid of the max-aggregated, min-implied rule outputs
//
// Evaluation: through FuzzyFastInference (bit for bit fuzzylite's result, much faster) when the rule
// base has the usual min/max/centroid form, otherwise through fuzzylite's Engine::process().
//
// Centroid resolution: fuzzylite's Centroid(N) integrates with the midpoint rule on N samples of the
// output range, not model.md's 401-point endpoint grid. The FLL sets N (the parameter
// centroid_resolution overrides it); tests/unit/control/test_fuzzy_depth.cpp measures the residual
// against the exact centroid.
//
// Exports: the normalised inputs, y, theta_d, the index of the strongest rule, the aggregated
// activation of each output term ("act_<term>") and every rule's firing strength
// ("fire_<error term>_<rate term>" for rules of the form 'if depth_error is A and
// depth_error_rate is B then ...', "fire_rule<n>" otherwise).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "control/basic_controller.hpp"

namespace divesim::control {

class FuzzyDepth final : public BasicController {
 public:
  // The default rule base file, relative to the data root.
  static constexpr const char* kDefaultRuleBase = "assets/fuzzy/depth_fuzzy.fll";

  // Reads and checks the FLL file. Throws std::invalid_argument naming the file when it cannot be
  // read or parsed, or lacks the variables depth_error, depth_error_rate and pitch_command.
  explicit FuzzyDepth(const std::filesystem::path& fll_file, std::string name = "fuzzy");
  ~FuzzyDepth() override;

  void reset() override;
  Output update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) override;

  // The static map y(e, edot) of the rule base for normalised inputs (clipped to [-1, 1]); this is
  // what update() evaluates, exposed for tests and for plotting the control surface.
  double evaluate(double e_normalised, double edot_normalised);
  // The same map through fuzzylite's Engine::process(): the reference the fast path is tested
  // against, and the path taken for rule bases outside FuzzyFastInference's form.
  double evaluate_with_fuzzylite(double e_normalised, double edot_normalised);
  bool uses_fast_inference() const;
  // Why the rule base is evaluated by fuzzylite itself (empty when the fast path is used).
  const std::string& fast_inference_refusal() const;

  std::size_t rule_count() const { return firing_.size(); }
  const std::vector<double>& firing_strengths() const { return firing_; }
  const std::vector<std::string>& output_terms() const { return output_terms_; }

 private:
  struct Engine;
  void parameters_changed() override;
  void record_output(double y);

  std::unique_ptr<Engine> engine_;
  // Parameters.
  double error_scale_ = 3.0;      // E [m]
  double rate_scale_ = 0.1;       // Edot [m/s]
  double pitch_scale_deg_ = 8.0;  // Theta [deg]
  double resolution_ = 200;       // centroid samples
  // Signals.
  double e_n_ = 0, edot_n_ = 0, y_ = 0, theta_d_ = 0, dominant_rule_ = 0;
  std::vector<std::string> output_terms_;
  std::vector<double> activation_;  // per output term
  std::vector<double> firing_;      // per rule
};

}  // namespace divesim::control

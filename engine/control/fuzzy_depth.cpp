#include "control/fuzzy_depth.hpp"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/input_error.hpp"
#include "common/text_file.hpp"
#include "control/fuzzy_fast_inference.hpp"

namespace divesim::control {

struct FuzzyDepth::Engine {
  std::unique_ptr<fl::Engine> engine;
  fl::InputVariable* error = nullptr;
  fl::InputVariable* rate = nullptr;
  fl::OutputVariable* output = nullptr;
  fl::IntegralDefuzzifier* defuzzifier = nullptr;
  std::vector<fl::Rule*> rules;
  std::unique_ptr<FuzzyFastInference> fast;  // null when the rule base is outside its form
  std::string fast_refusal;
};

namespace {

// A rule base that cannot be read is a bad constructor argument, like one that does not parse.
std::string read_rule_base(const std::filesystem::path& path) {
  try {
    return common::read_text_file(path);
  } catch (const common::InputError& e) {
    throw std::invalid_argument(std::string("fuzzy rule base: ") + e.what());
  }
}

// "fire_NB_PS" for 'if depth_error is NB and depth_error_rate is PS then ...'.
std::string firing_signal_name(const fl::Rule& rule, std::size_t index) {
  const fl::Antecedent* antecedent = rule.getAntecedent();
  const auto* root = antecedent ? dynamic_cast<const fl::Operator*>(antecedent->getExpression()) : nullptr;
  if (root && root->name == fl::Rule::andKeyword()) {
    const auto* left = dynamic_cast<const fl::Proposition*>(root->left);
    const auto* right = dynamic_cast<const fl::Proposition*>(root->right);
    if (left && right && left->term && right->term && left->hedges.empty() && right->hedges.empty() &&
        left->variable && left->variable->getName() == "depth_error" && right->variable &&
        right->variable->getName() == "depth_error_rate")
      return "fire_" + left->term->getName() + "_" + right->term->getName();
  }
  return "fire_rule" + std::to_string(index + 1);
}

}  // namespace

FuzzyDepth::FuzzyDepth(const std::filesystem::path& fll_file, std::string name)
    : BasicController(std::move(name)), engine_(std::make_unique<Engine>()) {
  const std::string where = "fuzzy rule base '" + fll_file.string() + "'";
  try {
    engine_->engine.reset(fl::FllImporter().fromString(read_rule_base(fll_file)));
  } catch (const fl::Exception& ex) {
    throw std::invalid_argument(where + ": " + ex.getWhat());
  }
  fl::Engine& e = *engine_->engine;
  const auto need = [&](auto* variable, const char* what) {
    if (!variable) throw std::invalid_argument(where + ": no " + std::string(what));
    return variable;
  };
  engine_->error = need(e.hasInputVariable("depth_error") ? e.getInputVariable("depth_error") : nullptr,
                        "input variable 'depth_error'");
  engine_->rate =
      need(e.hasInputVariable("depth_error_rate") ? e.getInputVariable("depth_error_rate") : nullptr,
           "input variable 'depth_error_rate'");
  engine_->output =
      need(e.hasOutputVariable("pitch_command") ? e.getOutputVariable("pitch_command") : nullptr,
           "output variable 'pitch_command'");
  engine_->defuzzifier = need(dynamic_cast<fl::IntegralDefuzzifier*>(engine_->output->getDefuzzifier()),
                              "integral (e.g. Centroid) defuzzifier on 'pitch_command'");
  if (e.numberOfRuleBlocks() == 0) throw std::invalid_argument(where + ": no rule block");
  std::string status;
  if (!e.isReady(&status)) throw std::invalid_argument(where + ": not ready:\n" + status);
  for (std::size_t b = 0; b < e.numberOfRuleBlocks(); ++b) {
    fl::RuleBlock* block = e.getRuleBlock(b);
    for (std::size_t r = 0; r < block->numberOfRules(); ++r) engine_->rules.push_back(block->getRule(r));
  }
  if (engine_->rules.empty()) throw std::invalid_argument(where + ": no rules");
  resolution_ = engine_->defuzzifier->getResolution();
  engine_->fast = FuzzyFastInference::compile(e, *engine_->error, *engine_->rate, *engine_->output,
                                              &engine_->fast_refusal);

  auto& p = params();
  p.add("error_scale", "m", "E: depth error mapped to the edge of the input range (3 m for 10 m steps)", 0.01,
        1000.0, &error_scale_);
  p.add("rate_scale", "m/s", "Edot: depth-error rate mapped to the edge of the input range", 1e-4, 10.0,
        &rate_scale_);
  p.add("pitch_scale_deg", "deg", "Theta: pitch command at y = 1 (8 deg at 0.5 m/s, 20 deg above 1.5 m/s)",
        0.0, 45.0, &pitch_scale_deg_);
  p.add("centroid_resolution", "-", "samples of fuzzylite's midpoint-rule centroid", 10.0, 100000.0,
        &resolution_, ParamKind::Integer);

  const std::size_t term_count = engine_->output->numberOfTerms();
  output_terms_.reserve(term_count);
  activation_.assign(term_count, 0.0);
  firing_.assign(engine_->rules.size(), 0.0);
  auto& s = signal_table();
  s.add("e_n", "-", "normalised depth error (z_d - z)/E, clipped", &e_n_);
  s.add("edot_n", "-", "normalised depth-error rate (dz_d/dt - dz/dt)/Edot, clipped", &edot_n_);
  s.add("y", "-", "defuzzified output", &y_);
  s.add("theta_d", "rad", "pitch command -Theta y", &theta_d_);
  s.add("dominant_rule", "-", "1-based index of the strongest rule in the FLL file", &dominant_rule_);
  // The two normalised inputs and the rule output (its firings are the rule table's page).
  s.explain({"e_n", "edot_n", "y"});
  for (std::size_t t = 0; t < term_count; ++t) {
    output_terms_.push_back(engine_->output->getTerm(t)->getName());
    s.add("act_" + output_terms_.back(), "-", "aggregated activation of output term " + output_terms_.back(),
          &activation_[t]);
  }
  for (std::size_t r = 0; r < engine_->rules.size(); ++r)
    s.add(firing_signal_name(*engine_->rules[r], r), "-", "firing strength: " + engine_->rules[r]->getText(),
          &firing_[r]);
  reset();
}

FuzzyDepth::~FuzzyDepth() = default;

void FuzzyDepth::parameters_changed() {
  engine_->defuzzifier->setResolution(static_cast<int>(resolution_));
  if (engine_->fast) engine_->fast->tabulate();
}

bool FuzzyDepth::uses_fast_inference() const {
  return engine_->fast != nullptr;
}

const std::string& FuzzyDepth::fast_inference_refusal() const {
  return engine_->fast_refusal;
}

void FuzzyDepth::reset() {
  engine_->engine->restart();
  e_n_ = edot_n_ = y_ = theta_d_ = dominant_rule_ = 0.0;
  std::fill(activation_.begin(), activation_.end(), 0.0);
  std::fill(firing_.begin(), firing_.end(), 0.0);
}

double FuzzyDepth::evaluate(double e_normalised, double edot_normalised) {
  if (!engine_->fast) return evaluate_with_fuzzylite(e_normalised, edot_normalised);
  e_n_ = std::clamp(e_normalised, -1.0, 1.0);
  edot_n_ = std::clamp(edot_normalised, -1.0, 1.0);
  record_output(engine_->fast->evaluate(e_n_, edot_n_, firing_, activation_));
  return y_;
}

double FuzzyDepth::evaluate_with_fuzzylite(double e_normalised, double edot_normalised) {
  e_n_ = std::clamp(e_normalised, -1.0, 1.0);
  edot_n_ = std::clamp(edot_normalised, -1.0, 1.0);
  engine_->error->setValue(e_n_);
  engine_->rate->setValue(edot_n_);
  engine_->engine->process();
  for (std::size_t r = 0; r < engine_->rules.size(); ++r)
    firing_[r] = engine_->rules[r]->getActivationDegree();
  const fl::Aggregated* aggregated = engine_->output->fuzzyOutput();
  for (std::size_t t = 0; t < activation_.size(); ++t)
    activation_[t] = aggregated->activationDegree(engine_->output->getTerm(t));
  record_output(engine_->output->getValue());
  return y_;
}

void FuzzyDepth::record_output(double y) {
  // No rule fired (possible only with an edited rule base that leaves gaps): command nothing.
  y_ = std::isfinite(y) ? y : 0.0;
  std::size_t strongest = 0;
  for (std::size_t r = 0; r < firing_.size(); ++r)
    if (firing_[r] > firing_[strongest]) strongest = r;
  dominant_rule_ = static_cast<double>(strongest + 1);
}

Output FuzzyDepth::update(const Measurement& m, const Reference& ref, const ActuatorFeedback&, double) {
  const double error = ref.z - m.z;
  const double error_rate = ref.z_dot - m.z_dot;
  evaluate(error / error_scale_, error_rate / rate_scale_);
  theta_d_ = -pitch_scale_deg_ * std::numbers::pi / 180.0 * y_;
  Output out;
  out.theta_cmd = theta_d_;
  return out;
}

}  // namespace divesim::control

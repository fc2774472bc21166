// A fast evaluator for the common two-input Mamdani rule base, built from a fuzzylite engine and
// giving bit for bit what fuzzylite's Engine::process() gives (tests/unit/control/test_fuzzy_depth.cpp
// checks it on a dense grid).
//
// Why: fuzzylite is slow on the 49-rule depth table, because every centroid sample walks the
// aggregated term list through virtual calls and every rule re-evaluates its antecedent tree; at 50 Hz
// it would dominate a closed-loop run (bench_control FuzzyInference; README "Figures").
// This evaluator keeps fuzzylite as the parser, the validator and the meaning of every operator, and
// only reorganises the arithmetic: input memberships once per term, per-term aggregation before the
// centroid (min(T, max(d1, d2)) == max(min(T, d1), min(T, d2)) exactly in floating point), and output
// memberships tabulated at fuzzylite's midpoint-rule sample points.
//
// It applies only to rule bases it can reproduce exactly: one enabled rule block with General
// activation, Minimum conjunction and implication, rules of the form 'if A is X and B is Y then C is Z'
// (no hedges), Maximum aggregation, the Centroid defuzzifier and no lock-previous. compile() says why
// not otherwise, and the caller falls back to fuzzylite's own process().
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fl {
class Engine;
class InputVariable;
class OutputVariable;
}  // namespace fl

namespace divesim::control {

class FuzzyFastInference {
 public:
  // nullptr, with the reason in *why_not, when the engine is outside the supported form.
  static std::unique_ptr<FuzzyFastInference> compile(const fl::Engine& engine, const fl::InputVariable& first,
                                                     const fl::InputVariable& second,
                                                     const fl::OutputVariable& output, std::string* why_not);

  // Tabulates the output terms at the defuzzifier's current resolution; call after it changes.
  void tabulate();

  // The crisp output for crisp inputs (NaN when no rule fires and the output's default is NaN), the
  // firing strength of every rule in file order and the aggregated activation of every output term.
  double evaluate(double first, double second, std::vector<double>& firing, std::vector<double>& activation);

 private:
  struct Rule {
    std::size_t first_term, second_term, output_term;
    double weight;
  };
  FuzzyFastInference(const fl::InputVariable& first, const fl::InputVariable& second,
                     const fl::OutputVariable& output, std::vector<Rule> rules);

  const fl::InputVariable& first_;
  const fl::InputVariable& second_;
  const fl::OutputVariable& output_;
  std::vector<Rule> rules_;
  std::vector<double> first_membership_, second_membership_;
  std::vector<std::size_t> active_terms_;
  std::vector<double> sample_x_;                              // midpoint-rule abscissae
  std::vector<double> aggregated_;                            // [sample] aggregated output membership
  std::vector<std::vector<double>> table_;                    // [output term][sample] membership
  std::vector<std::pair<std::size_t, std::size_t>> support_;  // [output term] nonzero samples [begin, end)
};

}  // namespace divesim::control

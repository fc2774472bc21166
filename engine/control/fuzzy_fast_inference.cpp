#include "control/fuzzy_fast_inference.hpp"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>

namespace divesim::control {

namespace {

std::size_t term_index(const fl::Variable& variable, const fl::Term* term) {
  for (std::size_t t = 0; t < variable.numberOfTerms(); ++t)
    if (variable.getTerm(t) == term) return t;
  return variable.numberOfTerms();
}

// The value fuzzylite's Variable::setValue would store.
double stored_value(const fl::Variable& variable, double value) {
  return variable.isLockValueInRange() ? fl::Op::bound(value, variable.getMinimum(), variable.getMaximum())
                                       : value;
}

bool plain(const fl::Proposition* p) {
  return p != nullptr && p->term != nullptr && p->hedges.empty();
}

}  // namespace

std::unique_ptr<FuzzyFastInference> FuzzyFastInference::compile(const fl::Engine& engine,
                                                                const fl::InputVariable& first,
                                                                const fl::InputVariable& second,
                                                                const fl::OutputVariable& output,
                                                                std::string* why_not) {
  const auto refuse = [&](const std::string& reason) -> std::unique_ptr<FuzzyFastInference> {
    if (why_not) *why_not = reason;
    return nullptr;
  };
  if (engine.numberOfRuleBlocks() != 1) return refuse("more than one rule block");
  const fl::RuleBlock& block = *engine.getRuleBlock(0);
  if (!block.isEnabled()) return refuse("the rule block is disabled");
  if (block.getActivation() != nullptr && dynamic_cast<const fl::General*>(block.getActivation()) == nullptr)
    return refuse("activation other than General");
  if (dynamic_cast<const fl::Minimum*>(block.getConjunction()) == nullptr)
    return refuse("conjunction other than Minimum");
  if (dynamic_cast<const fl::Minimum*>(block.getImplication()) == nullptr)
    return refuse("implication other than Minimum");
  if (dynamic_cast<const fl::Maximum*>(output.getAggregation()) == nullptr)
    return refuse("aggregation other than Maximum");
  if (dynamic_cast<const fl::Centroid*>(output.getDefuzzifier()) == nullptr)
    return refuse("defuzzifier other than Centroid");
  if (output.isLockPreviousValue()) return refuse("lock-previous is on");
  if (!first.isEnabled() || !second.isEnabled() || !output.isEnabled())
    return refuse("a variable is disabled");

  std::vector<Rule> rules;
  for (std::size_t r = 0; r < block.numberOfRules(); ++r) {
    const fl::Rule& rule = *block.getRule(r);
    if (!rule.isEnabled() || !rule.isLoaded())
      return refuse("rule " + std::to_string(r + 1) + " is not active");
    const auto* root = dynamic_cast<const fl::Operator*>(rule.getAntecedent()->getExpression());
    const auto* left = root ? dynamic_cast<const fl::Proposition*>(root->left) : nullptr;
    const auto* right = root ? dynamic_cast<const fl::Proposition*>(root->right) : nullptr;
    const auto& conclusions = rule.getConsequent()->conclusions();
    if (!root || root->name != fl::Rule::andKeyword() || !plain(left) || !plain(right) ||
        left->variable != &first || right->variable != &second || conclusions.size() != 1 ||
        !plain(conclusions[0]) || conclusions[0]->variable != &output)
      return refuse("rule " + std::to_string(r + 1) + " is not of the form 'if " + first.getName() +
                    " is A and " + second.getName() + " is B then " + output.getName() + " is C'");
    rules.push_back({term_index(first, left->term), term_index(second, right->term),
                     term_index(output, conclusions[0]->term), rule.getWeight()});
  }
  if (rules.empty()) return refuse("no rules");
  std::unique_ptr<FuzzyFastInference> result(new FuzzyFastInference(first, second, output, std::move(rules)));
  result->tabulate();
  return result;
}

FuzzyFastInference::FuzzyFastInference(const fl::InputVariable& first, const fl::InputVariable& second,
                                       const fl::OutputVariable& output, std::vector<Rule> rules)
    : first_(first),
      second_(second),
      output_(output),
      rules_(std::move(rules)),
      first_membership_(first.numberOfTerms()),
      second_membership_(second.numberOfTerms()) {
  active_terms_.reserve(output.numberOfTerms());
}

void FuzzyFastInference::tabulate() {
  // The same abscissae, computed by the same expression, as fl::Centroid::defuzzify.
  const auto& centroid = dynamic_cast<const fl::Centroid&>(*output_.getDefuzzifier());
  const int resolution = centroid.getResolution();
  const double minimum = output_.getMinimum();
  const double maximum = output_.getMaximum();
  const double dx = (maximum - minimum) / resolution;
  sample_x_.resize(static_cast<std::size_t>(std::max(resolution, 0)));
  aggregated_.assign(sample_x_.size(), 0.0);
  for (int i = 0; i < resolution; ++i) sample_x_[static_cast<std::size_t>(i)] = minimum + (i + 0.5) * dx;
  table_.assign(output_.numberOfTerms(), {});
  support_.assign(table_.size(), {0, 0});
  for (std::size_t t = 0; t < table_.size(); ++t) {
    const fl::Term& term = *output_.getTerm(t);
    table_[t].reserve(sample_x_.size());
    for (const double x : sample_x_) table_[t].push_back(term.membership(x));
    const auto nonzero = [](double mu) { return mu != 0.0; };
    const auto first = std::find_if(table_[t].begin(), table_[t].end(), nonzero);
    const auto last = std::find_if(table_[t].rbegin(), table_[t].rend(), nonzero).base();
    if (first < last)
      support_[t] = {static_cast<std::size_t>(first - table_[t].begin()),
                     static_cast<std::size_t>(last - table_[t].begin())};
  }
}

double FuzzyFastInference::evaluate(double first, double second, std::vector<double>& firing,
                                    std::vector<double>& activation) {
  const double a = stored_value(first_, first);
  const double b = stored_value(second_, second);
  for (std::size_t t = 0; t < first_membership_.size(); ++t)
    first_membership_[t] = first_.getTerm(t)->membership(a);
  for (std::size_t t = 0; t < second_membership_.size(); ++t)
    second_membership_[t] = second_.getTerm(t)->membership(b);

  firing.resize(rules_.size());
  activation.assign(table_.size(), 0.0);
  active_terms_.clear();
  for (std::size_t r = 0; r < rules_.size(); ++r) {
    const Rule& rule = rules_[r];
    const double degree =
        rule.weight * std::min(first_membership_[rule.first_term], second_membership_[rule.second_term]);
    firing[r] = degree;
    // fl::Rule::trigger adds a rule's output only when its degree exceeds zero by fuzzylite's macheps.
    if (!fl::Op::isGt(degree, 0.0)) continue;
    double& act = activation[rule.output_term];
    if (act == 0.0) active_terms_.push_back(rule.output_term);
    act = std::max(act, degree);
  }

  double result = output_.getDefaultValue();  // fuzzylite's value when no rule fires
  const double minimum = output_.getMinimum();
  const double maximum = output_.getMaximum();
  if (!active_terms_.empty()) {
    if (!std::isfinite(minimum + maximum)) {
      result = fl::nan;
    } else {
      // The aggregated membership y at each sample, term by term over each term's own support:
      // outside it the term adds max(y, min(0, activation)) == y. Samples where every active term
      // is zero add exactly nothing to either sum, so the sums run over the union of the supports.
      std::size_t begin = sample_x_.size(), end = 0;
      for (const std::size_t t : active_terms_) {
        begin = std::min(begin, support_[t].first);
        end = std::max(end, support_[t].second);
      }
      std::fill(aggregated_.begin() + static_cast<std::ptrdiff_t>(begin),
                aggregated_.begin() + static_cast<std::ptrdiff_t>(end), 0.0);
      for (const std::size_t t : active_terms_) {
        const double* row = table_[t].data();
        const double act = activation[t];
        double* y = aggregated_.data();
        for (std::size_t i = support_[t].first; i < support_[t].second; ++i)
          y[i] = std::max(y[i], std::min(row[i], act));
      }
      double area = 0.0, centroid = 0.0;
      for (std::size_t i = begin; i < end; ++i) {
        centroid += aggregated_[i] * sample_x_[i];
        area += aggregated_[i];
      }
      result = centroid / area;
    }
  }
  return stored_value(output_, result);
}

}  // namespace divesim::control

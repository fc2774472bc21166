// The claim on the shipped sweep (docs/sweeps.md §6) (assets/sweeps/uncertainty.toml): under model mismatch
// (the plant has Set A's linear terms while the controllers keep Set B, the estimated terms +-50 %, the fin
// +-20 %, BG +-25 %, W - B up to +-22.4 N) the adaptive controllers hold depth better than their fixed-gain
// counterparts.
//
// Metric: the steady-state depth error |e_ss| (target minus the mean depth over the last 30 s of the
// 600 s dive), which is what adaptation is for: the fixed-gain loops leave an offset when the
// plant is not the model (docs/model.md §3b-c). Data: the calm-water cases of the sweep - mismatch
// alone - for both dives (10 m at 0.5 and at 1.5 m/s), all 20 plants, paired plant by plant. These
// are runs of the shipped sweep itself (same indices, same seeds), so the numbers are the ones its
// summary.json reports for these cases.
//
// Margins, from the sweep as shipped (docs/sweeps.md lists the full table):
//   backstepping_adaptive vs backstepping: lower |e_ss| in 37 of 40 pairs; per dive the median is
//     at most 10 % of the fixed one (measured: 0.0003 vs 0.0055 m and 3e-7 vs 0.0021 m).
//   fuzzy_mrac vs fuzzy_pid: lower |e_ss| in 31 of 40 pairs; per dive the median is lower by at
//     least 5 % (measured: 0.436 vs 0.476 m, -8 %, and 0.0055 vs 0.0155 m, -64 %).
// The thresholds below leave room for small numeric changes, not for a change of the outcome.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/paths.hpp"
#include "sweep/definition.hpp"
#include "sweep/run.hpp"
#include "sweep/summary.hpp"

namespace divesim::sim {
namespace {

std::size_t index_of(const std::vector<std::string>& v, const std::string& x) {
  return static_cast<std::size_t>(std::find(v.begin(), v.end(), x) - v.begin());
}

struct Paired {
  std::size_t wins = 0, pairs = 0;
  double better_median = 0, baseline_median = 0;
};

class ShippedSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    def_ = new sweep::SweepDefinition(sweep::load_sweep(common::data_path("assets/sweeps/uncertainty.toml")));
    std::vector<std::int64_t> indices;
    for (const char* c : {"backstepping_adaptive", "backstepping", "fuzzy_mrac", "fuzzy_pid"})
      for (const auto& m : {"dive10m_0p5", "dive10m_1p5"})
        for (std::int64_t s = 0; s < def_->samples; ++s) indices.push_back(run_index(c, m, "calm", s));
    std::sort(indices.begin(), indices.end());
    const auto records = sweep::run_sweep(*def_, indices, 2);
    records_ = new std::map<std::int64_t, sweep::RunRecord>;
    for (const auto& r : records) (*records_)[r.index] = r;
  }
  static void TearDownTestSuite() {
    delete def_;
    delete records_;
  }

  static std::int64_t run_index(const std::string& controller, const std::string& manoeuvre,
                                const std::string& disturbance, std::int64_t sample) {
    std::vector<std::string> c, m, d;
    for (const auto& x : def_->controllers) c.push_back(x.label);
    for (const auto& x : def_->manoeuvres) m.push_back(x.name);
    for (const auto& x : def_->disturbances) d.push_back(x.name);
    const std::size_t k =
        (index_of(c, controller) * m.size() + index_of(m, manoeuvre)) * d.size() + index_of(d, disturbance);
    return static_cast<std::int64_t>(k) * def_->samples + sample;
  }

  static Paired compare(const std::string& better, const std::string& baseline,
                        const std::string& manoeuvre) {
    const auto& names = sweep::run_metric_names();
    const auto k =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), "abs_steady_error_m") - names.begin());
    Paired p;
    std::vector<double> a, b;
    for (std::int64_t s = 0; s < def_->samples; ++s) {
      const double x = records_->at(run_index(better, manoeuvre, "calm", s)).metrics[k];
      const double y = records_->at(run_index(baseline, manoeuvre, "calm", s)).metrics[k];
      ++p.pairs;
      if (x < y) ++p.wins;
      a.push_back(x);
      b.push_back(y);
    }
    p.better_median = sweep::metric_stats(a).p50;
    p.baseline_median = sweep::metric_stats(b).p50;
    return p;
  }

  static sweep::SweepDefinition* def_;
  static std::map<std::int64_t, sweep::RunRecord>* records_;
};

sweep::SweepDefinition* ShippedSweep::def_ = nullptr;
std::map<std::int64_t, sweep::RunRecord>* ShippedSweep::records_ = nullptr;

TEST_F(ShippedSweep, IsTheThousandRunSweepOfTheReadme) {
  EXPECT_EQ(def_->run_count(), 1000);
  EXPECT_EQ(def_->samples, 20);
  for (const auto& c : def_->cases) {
    EXPECT_EQ(c.scenario.duration, 600.0) << c.id;
    EXPECT_EQ(c.scenario.uncertainty.plant_linear_set, std::optional<std::string>("A")) << c.id;
    EXPECT_EQ(c.scenario.vehicle.params.linear_set, "B") << "the controllers' model stays Set B";
  }
}

TEST_F(ShippedSweep, AdaptiveBacksteppingRemovesTheOffsetOfFixedBackstepping) {
  std::size_t wins = 0, pairs = 0;
  for (const char* m : {"dive10m_0p5", "dive10m_1p5"}) {
    const Paired p = compare("backstepping_adaptive", "backstepping", m);
    wins += p.wins;
    pairs += p.pairs;
    EXPECT_LE(p.better_median, 0.1 * p.baseline_median)
        << m << ": " << p.better_median << " vs " << p.baseline_median;
  }
  EXPECT_GE(wins, 34u) << "of " << pairs << " paired plants";
}

TEST_F(ShippedSweep, FuzzyMracHoldsDepthBetterThanFuzzyOverFixedPid) {
  std::size_t wins = 0, pairs = 0;
  for (const char* m : {"dive10m_0p5", "dive10m_1p5"}) {
    const Paired p = compare("fuzzy_mrac", "fuzzy_pid", m);
    wins += p.wins;
    pairs += p.pairs;
    EXPECT_LE(p.better_median, 0.95 * p.baseline_median)
        << m << ": " << p.better_median << " vs " << p.baseline_median;
  }
  EXPECT_GE(wins, 28u) << "of " << pairs << " paired plants";
}

}  // namespace
}  // namespace divesim::sim

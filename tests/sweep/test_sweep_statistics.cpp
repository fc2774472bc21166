// The arithmetic of the summary: statistics with missing values, type-7 percentiles, paired
// comparisons, failure kinds from a run's telemetry, and envelopes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sweep/plan.hpp"
#include "sweep/summary.hpp"
#include "sweep/sweep_test_support.hpp"

namespace divesim::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(SweepStatistics, PercentilesInterpolateBetweenOrderStatisticsLikeNumpy) {
  const std::vector<double> v = {1, 2, 3, 4};
  // numpy.percentile([1, 2, 3, 4], [0, 5, 25, 50, 95, 100]) = 1, 1.15, 1.75, 2.5, 3.85, 4
  EXPECT_DOUBLE_EQ(sweep::percentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(sweep::percentile(v, 0.05), 1.15);
  EXPECT_DOUBLE_EQ(sweep::percentile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(sweep::percentile(v, 0.50), 2.5);
  EXPECT_DOUBLE_EQ(sweep::percentile(v, 0.95), 3.85);
  EXPECT_DOUBLE_EQ(sweep::percentile(v, 1.0), 4.0);
  EXPECT_TRUE(std::isnan(sweep::percentile({}, 0.5)));
}

TEST(SweepStatistics, MissingValuesAreCountedNotAveraged) {
  const sweep::MetricStats s = sweep::metric_stats({3.0, kNaN, 1.0, 2.0, kNaN});
  EXPECT_EQ(s.n, 3u);
  EXPECT_EQ(s.missing, 2u);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.std, 1.0);  // sample standard deviation
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.p50, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 3.0);
  const sweep::MetricStats none = sweep::metric_stats({kNaN});
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
  // The order of the values does not matter, to the last bit (sums run over the sorted values).
  const sweep::MetricStats a = sweep::metric_stats({0.1, 0.7, 1e-17, 0.3}),
                           b = sweep::metric_stats({0.3, 1e-17, 0.7, 0.1});
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.std, b.std);
}

// A plan of 2 controllers x 1 manoeuvre x 1 disturbance x 4 samples with chosen IAE values.
struct Synthetic {
  sweep::SweepPlan plan;
  std::vector<sweep::RunRecord> records;
};

Synthetic synthetic(const std::vector<double>& first, const std::vector<double>& second) {
  Synthetic s;
  s.plan.controllers = {"adaptive", "fixed"};
  s.plan.manoeuvres = {"dive"};
  s.plan.disturbances = {"calm"};
  s.plan.samples = 4;
  s.plan.case_durations = {10.0, 10.0};
  s.plan.start_depths = {5.0};
  s.plan.depth_points = {{scenario::DepthPoint{2.0, 7.0, std::nullopt}}};
  s.plan.comparisons = {{"adaptive", "fixed", "iae_m_s"}};
  const std::size_t iae = static_cast<std::size_t>(
      std::find(sweep::run_metric_names().begin(), sweep::run_metric_names().end(), "iae_m_s") -
      sweep::run_metric_names().begin());
  for (std::int64_t i = 0; i < 8; ++i) {
    sweep::RunRecord r;
    r.index = i;
    r.case_index = static_cast<std::size_t>(i / 4);
    r.sample = i % 4;
    r.metrics.assign(sweep::run_metric_names().size(), 0.0);
    r.metrics[iae] = (i < 4 ? first : second)[static_cast<std::size_t>(i % 4)];
    r.depth.assign(11, 5.0 + static_cast<double>(i));
    r.pitch.assign(11, 0.01 * static_cast<double>(i));
    if (i == 5) r.failures = {"broached", "not_settled"};
    s.records.push_back(r);
  }
  return s;
}

TEST(SweepStatistics, ComparisonsArePairedBySample) {
  // Sample 0: a win; 1: a loss; 2: equal; 3: the baseline never got there (NaN) - a win.
  const Synthetic s = synthetic({1.0, 5.0, 3.0, 2.0}, {2.0, 4.0, 3.0, kNaN});
  const sweep::SweepSummary summary = sweep::summarize_sweep(s.plan, s.records);
  ASSERT_EQ(summary.comparisons.size(), 2u);  // the one manoeuvre x disturbance, then pooled
  const sweep::ComparisonSummary& c = summary.comparisons.back();
  EXPECT_EQ(c.manoeuvre, "*");
  EXPECT_EQ(c.pairs, 4u);
  EXPECT_EQ(c.wins, 2u);
  EXPECT_EQ(c.losses, 1u);
  EXPECT_EQ(c.ties, 1u);
  EXPECT_EQ(c.difference.n, 3u);            // the NaN pair has no difference
  EXPECT_DOUBLE_EQ(c.difference.p50, 0.0);  // differences -1, +1, 0
  // Failures by kind: run 5 is the second controller's.
  ASSERT_EQ(summary.controllers.size(), 2u);
  EXPECT_EQ(summary.controllers[0].failed, 0u);
  EXPECT_EQ(summary.controllers[1].failed, 1u);
  EXPECT_EQ(summary.controllers[1].failures, (std::vector<std::size_t>{0, 1, 0, 1}));
  EXPECT_EQ(summary.controllers[1].metrics[0].n, 4u);
}

TEST(SweepStatistics, TheSummaryNeedsEveryRunInIndexOrder) {
  Synthetic s = synthetic({1, 2, 3, 4}, {1, 2, 3, 4});
  std::swap(s.records[2], s.records[3]);
  EXPECT_THROW(sweep::summarize_sweep(s.plan, s.records), std::invalid_argument);
  s.records.pop_back();
  EXPECT_THROW(sweep::summarize_sweep(s.plan, s.records), std::invalid_argument);
}

TEST(SweepStatistics, EnvelopesAreBandsOverTheRunsOfACase) {
  Synthetic s = synthetic({1, 2, 3, 4}, {1, 2, 3, 4});
  s.records[1].depth[10] = kNaN;  // a run that stopped early leaves the band, not a NaN in it
  const sweep::Envelope e = sweep::case_envelope(s.plan, s.records, 0);
  ASSERT_EQ(e.t.size(), 11u);
  EXPECT_EQ(e.runs, 4u);
  // Depths of runs 0..3 are 5, 6, 7, 8.
  EXPECT_DOUBLE_EQ(e.depth.min[0], 5.0);
  EXPECT_DOUBLE_EQ(e.depth.max[0], 8.0);
  EXPECT_DOUBLE_EQ(e.depth.p50[0], 6.5);
  EXPECT_DOUBLE_EQ(e.depth.p05[0], 5.15);
  EXPECT_DOUBLE_EQ(e.depth.p50[10], 7.0);  // 5, 7, 8
  EXPECT_DOUBLE_EQ(e.pitch.max[0], 0.03);
  // The reference: 5 m until the step at t = 2 s, then 7 m.
  EXPECT_DOUBLE_EQ(e.reference[1], 5.0);
  EXPECT_DOUBLE_EQ(e.reference[3], 7.0);
}

// Failure kinds from a run's telemetry, against the small sweep's limits (30 deg, 0.5 m, 0.5 m).
TEST(SweepStatistics, FailureKindsComeFromTheRunsTelemetry) {
  const sweep::SweepDefinition& def = testing::small_sweep();
  const auto telemetry = [](double min_z, double max_pitch, double final_z, bool complete) {
    telemetry::Telemetry t;
    t.complete = complete;
    for (int k = 0; k <= 600; ++k) {  // 120 s at 5 Hz
      telemetry::Sample s;
      s.t = 0.2 * k;
      s.depth_ref = 8.0;
      s.z = k < 10 ? 5.0 : k < 20 ? min_z : k < 300 ? 5.0 + 3.0 * (k - 20) / 280.0 : final_z;
      s.pitch = k == 50 ? max_pitch : 0.0;
      t.samples.push_back(s);
    }
    return t;
  };
  const auto kinds = [&](const telemetry::Telemetry& t) { return sweep::reduce_run(def, 0, t, {}).failures; };
  EXPECT_TRUE(kinds(telemetry(5.0, 0.1, 8.0, true)).empty());
  EXPECT_EQ(kinds(telemetry(0.3, 0.1, 8.0, true)), (std::vector<std::string>{"broached"}));
  EXPECT_EQ(kinds(telemetry(5.0, 0.6, 8.0, true)), (std::vector<std::string>{"pitch_limit"}));
  EXPECT_EQ(kinds(telemetry(5.0, 0.1, 8.7, true)), (std::vector<std::string>{"not_settled"}));
  EXPECT_EQ(kinds(telemetry(0.3, -0.6, 7.0, false)),
            (std::vector<std::string>{"stopped", "broached", "pitch_limit", "not_settled"}));
  const sweep::RunRecord r = sweep::reduce_run(def, 0, telemetry(5.0, 0.1, 8.0, true), {});
  EXPECT_EQ(r.depth.size(), 121u);  // every 5th sample: 1 Hz
  EXPECT_DOUBLE_EQ(r.depth[120], 8.0);
  const auto min_depth = static_cast<std::size_t>(
      std::find(sweep::run_metric_names().begin(), sweep::run_metric_names().end(), "min_depth_m") -
      sweep::run_metric_names().begin());
  ASSERT_LT(min_depth, r.metrics.size());
  EXPECT_DOUBLE_EQ(r.metrics[min_depth], 5.0);
}

}  // namespace
}  // namespace divesim::sim

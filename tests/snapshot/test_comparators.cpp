// The comparison machinery itself: tolerances, golden thinning and rounding, telemetry and metrics diffs.
// A golden suite whose comparator cannot see a change guards nothing, so each check here plants a
// difference just past a bound and one just inside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "metrics_table.hpp"
#include "snapshot_run.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "telemetry_diff.hpp"
#include "tolerance.hpp"

namespace divesim::snapshot {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

telemetry::Telemetry synthetic(std::size_t samples, double output_rate) {
  telemetry::Telemetry t;
  t.scenario = "synthetic";
  t.controller = "pid";
  t.gains = {{"kp", 0.5}, {"ki", 0.01}};
  t.signal_names = {"integral[m_s]"};
  for (std::size_t i = 0; i < samples; ++i) {
    telemetry::Sample s;
    s.t = static_cast<double>(i) / output_rate;
    s.x = 0.5 * s.t;
    s.z = 20.0 + 0.01 * s.t;
    s.pitch = -0.05 * std::sin(0.1 * s.t);
    s.u = 0.5;
    s.w = 0.01;
    s.q = 0.001 * std::cos(0.1 * s.t);
    s.stern = s.stern_cmd = 0.2;
    s.thrust = s.thrust_cmd = 8.85;
    s.depth_ref = 25.0;
    s.pitch_cmd = kNaN;
    s.speed_ref = 0.5;
    s.signals = {0.3 * s.t};
    t.samples.push_back(s);
  }
  return t;
}

TEST(Tolerance, AbsoluteAndRelativePartsAddUp) {
  const Tolerance tol{1e-4, 1e-6};
  EXPECT_DOUBLE_EQ(tol.bound(100.0), 2e-4);
  EXPECT_TRUE(tol.accepts(100.0, 100.0 + 1.9e-4));
  EXPECT_FALSE(tol.accepts(100.0, 100.0 + 2.1e-4));
  EXPECT_FALSE(tol.accepts(100.0, 100.0 - 2.1e-4));
}

TEST(Tolerance, NaNMatchesOnlyNaN) {
  const Tolerance tol{1.0, 1.0};
  EXPECT_TRUE(tol.accepts(kNaN, kNaN));
  EXPECT_FALSE(tol.accepts(kNaN, 0.0));
  EXPECT_FALSE(tol.accepts(0.0, kNaN));
  EXPECT_FALSE(tol.accepts(0.0, std::numeric_limits<double>::infinity()));
}

TEST(Tolerance, ColumnsAreBoundByTheirUnits) {
  EXPECT_EQ(telemetry_tolerance("t_s").abs, 1e-9);
  EXPECT_EQ(telemetry_tolerance("z_m").abs, 1e-4);
  EXPECT_EQ(telemetry_tolerance("pitch_rad").abs, 1e-5);
  EXPECT_EQ(telemetry_tolerance("u_m_s").abs, 1e-5);
  EXPECT_EQ(telemetry_tolerance("q_rad_s").abs, 1e-6);
  EXPECT_EQ(telemetry_tolerance("thrust_N").abs, 1e-4);
  EXPECT_EQ(telemetry_tolerance("vartheta1[-]").rel, 1e-5);
  EXPECT_EQ(metric_tolerance("depth_rise_time_s").abs, 1e-9);
  EXPECT_EQ(metric_tolerance("stern_saturated_time_s").abs, 1e-9);
}

TEST(GoldenThinning, KeepsOneSampleEveryPeriodAndTheLast) {
  const double rate = 10.0;
  const telemetry::Telemetry full = synthetic(123, rate);  // t = 0 ... 12.2 s
  const telemetry::Telemetry thin = golden_telemetry(full, rate);
  ASSERT_EQ(thin.samples.size(), 4U);
  EXPECT_EQ(thin.samples[0].t, 0.0);
  EXPECT_EQ(thin.samples[1].t, 5.0);
  EXPECT_EQ(thin.samples[2].t, 10.0);
  EXPECT_EQ(thin.samples[3].t, round_for_golden(full.samples.back().t));
  EXPECT_EQ(thin.signal_names, full.signal_names);
  EXPECT_EQ(thin.gains, full.gains);
}

TEST(GoldenThinning, RoundsToNineSignificantDigitsAndKeepsNaN) {
  EXPECT_EQ(round_for_golden(0.1234567894999), 0.123456789);
  EXPECT_EQ(round_for_golden(2.3000000000000003), 2.3);
  EXPECT_EQ(round_for_golden(-1234567.891), -1234567.89);
  EXPECT_TRUE(std::isnan(round_for_golden(kNaN)));
  // Rounding error is far inside every tolerance.
  const double v = 312.987654321987;
  EXPECT_LT(std::fabs(round_for_golden(v) - v), telemetry_tolerance("x_m").bound(v) / 100.0);
}

TEST(GoldenThinning, SurvivesTheCsvRoundTripExactly) {
  const telemetry::Telemetry thin = golden_telemetry(synthetic(60, 10.0), 10.0);
  std::ostringstream out;
  telemetry::write_telemetry_csv(thin, out);
  const TelemetryDiff diff = compare_telemetry(thin, telemetry::parse_telemetry_csv(out.str(), "thin"));
  EXPECT_TRUE(diff.ok()) << diff.summary();
}

TEST(TelemetryDiff, IdenticalTelemetryPasses) {
  const auto t = synthetic(50, 10.0);
  EXPECT_TRUE(compare_telemetry(t, t).ok());
}

TEST(TelemetryDiff, AValueJustPastItsBoundIsReportedWithColumnAndTime) {
  const auto expected = synthetic(50, 10.0);
  auto actual = expected;
  actual.samples[30].z += 1.2 * telemetry_tolerance("z_m").bound(expected.samples[30].z);
  const TelemetryDiff diff = compare_telemetry(expected, actual);
  ASSERT_EQ(diff.mismatches.size(), 1U);
  EXPECT_EQ(diff.mismatches[0].column, "z_m");
  EXPECT_DOUBLE_EQ(diff.mismatches[0].t, 3.0);
  ASSERT_EQ(diff.columns.size(), 1U);
  EXPECT_NEAR(diff.columns[0].worst_excess, 1.2, 1e-6);
  EXPECT_NE(diff.summary().find("z_m: 1 samples"), std::string::npos) << diff.summary();
  EXPECT_NE(diff.csv().find("\n3,z_m,"), std::string::npos) << diff.csv();
}

TEST(TelemetryDiff, AValueInsideItsBoundPasses) {
  const auto expected = synthetic(50, 10.0);
  auto actual = expected;
  actual.samples[30].pitch += 0.8 * telemetry_tolerance("pitch_rad").bound(expected.samples[30].pitch);
  actual.samples[31].signals[0] *= 1.0 + 0.5 * telemetry_tolerance("integral[m_s]").rel;
  EXPECT_TRUE(compare_telemetry(expected, actual).ok());
}

TEST(TelemetryDiff, ANumberWhereTheGoldenHasNaNFails) {
  const auto expected = synthetic(10, 10.0);
  auto actual = expected;
  actual.samples[4].pitch_cmd = 0.0;
  const TelemetryDiff diff = compare_telemetry(expected, actual);
  ASSERT_EQ(diff.mismatches.size(), 1U);
  EXPECT_EQ(diff.mismatches[0].column, "pitch_cmd_rad");
}

TEST(TelemetryDiff, WorstViolationPerColumnIsKept) {
  const auto expected = synthetic(50, 10.0);
  auto actual = expected;
  for (std::size_t i = 10; i < 20; ++i) actual.samples[i].u += 1e-4 * static_cast<double>(i);
  const TelemetryDiff diff = compare_telemetry(expected, actual);
  ASSERT_EQ(diff.columns.size(), 1U);
  EXPECT_EQ(diff.columns[0].violations, 10U);
  EXPECT_DOUBLE_EQ(diff.columns[0].t, 1.9);
}

TEST(TelemetryDiff, IdentityAndShapeMustMatchExactly) {
  const auto expected = synthetic(20, 10.0);
  auto gain = expected;
  gain.gains["kp"] = 0.5000001;
  EXPECT_FALSE(compare_telemetry(expected, gain).structural.empty());
  auto controller = expected;
  controller.controller = "fuzzy_mrac";
  EXPECT_FALSE(compare_telemetry(expected, controller).structural.empty());
  auto shorter = expected;
  shorter.samples.pop_back();
  EXPECT_FALSE(compare_telemetry(expected, shorter).structural.empty());
  auto stopped = expected;
  stopped.complete = false;
  stopped.stop_reason = "non-finite state";
  EXPECT_FALSE(compare_telemetry(expected, stopped).structural.empty());
  auto signals = expected;
  signals.signal_names = {"other[-]"};
  EXPECT_FALSE(compare_telemetry(expected, signals).structural.empty());
}

MetricsTable sample_metrics() {
  telemetry::RunMetrics m;
  m.scenario = "synthetic";
  m.duration = 600.0;
  telemetry::StepResponse step;
  step.step_time = 10.0;
  step.initial = 5.0;
  step.target = 10.0;
  step.rise_time = 41.2;
  step.overshoot = 3.5;
  step.iae = 123.4;
  m.depth = step;  // settling times left NaN: never reached
  m.pitch_min = -0.1;
  m.pitch_max = 0.05;
  m.final_depth = 10.01;
  return metrics_table(m);
}

TEST(MetricsDiff, NamesCarryUnitsAndOnlyTrackedReferencesAppear) {
  const MetricsTable table = sample_metrics();
  const auto has = [&](const std::string& name) {
    return std::any_of(table.begin(), table.end(), [&](const auto& e) { return e.first == name; });
  };
  EXPECT_TRUE(has("depth_rise_time_s"));
  EXPECT_TRUE(has("depth_iae_m_s"));
  EXPECT_FALSE(has("pitch_rise_time_s"));
  EXPECT_TRUE(has("final_depth_m"));
}

TEST(MetricsDiff, CsvRoundTripIsExactIncludingNaN) {
  const MetricsTable table = sample_metrics();
  const auto file =
      std::filesystem::path(DIVESIM_BINARY_DIR) / "test_artifacts" / "snapshot" / "metrics_roundtrip.csv";
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << metrics_csv(table);
  const MetricsTable back = read_metrics_csv(file);
  EXPECT_TRUE(compare_metrics(table, back).ok()) << compare_metrics(table, back).summary();
  ASSERT_EQ(back.size(), table.size());
}

TEST(MetricsDiff, AnEventOneSampleLaterAndAFigurePastItsBoundFail) {
  const MetricsTable expected = sample_metrics();
  auto later = expected;
  for (auto& [name, value] : later) {
    if (name == "depth_rise_time_s") value += 0.1;
  }
  EXPECT_FALSE(compare_metrics(expected, later).ok());
  auto deeper = expected;
  for (auto& [name, value] : deeper) {
    if (name == "final_depth_m") value += 2.0 * metric_tolerance(name).bound(value);
  }
  const MetricsDiff diff = compare_metrics(expected, deeper);
  ASSERT_EQ(diff.problems.size(), 1U);
  EXPECT_NE(diff.problems[0].find("final_depth_m"), std::string::npos);
}

TEST(MetricsDiff, AMissingOrExtraMetricFails) {
  const MetricsTable expected = sample_metrics();
  auto fewer = expected;
  fewer.pop_back();
  EXPECT_FALSE(compare_metrics(expected, fewer).ok());
  auto more = expected;
  more.emplace_back("new_metric", 1.0);
  EXPECT_FALSE(compare_metrics(expected, more).ok());
}

}  // namespace
}  // namespace divesim::snapshot

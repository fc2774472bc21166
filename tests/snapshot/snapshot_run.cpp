#include "snapshot_run.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "scenario/scenario_file.hpp"
#include "sim/simulation.hpp"

namespace divesim::snapshot {

scenario::Scenario load_snapshot_scenario(const std::filesystem::path& file) {
  scenario::Scenario scenario = scenario::load_scenario(file);
  if (scenario.duration > kMaxSnapshotDuration) {
    const auto& p = scenario.physics;
    const double outputs = std::floor(kMaxSnapshotDuration * p.output_rate);
    scenario.duration = outputs / p.output_rate;
    scenario.control_ticks = static_cast<std::int64_t>(outputs) * p.control_ticks_per_output;
  }
  return scenario;
}

SnapshotRun run_snapshot(const scenario::Scenario& scenario) {
  sim::Simulation simulation(scenario);
  simulation.run();
  SnapshotRun run;
  run.telemetry = simulation.take_telemetry();
  run.metrics = telemetry::compute_metrics(run.telemetry, scenario.actuators.limits.stern.angle_limit);
  return run;
}

double round_for_golden(double v) {
  if (!std::isfinite(v)) return v;
  // Through text, so the result is exactly the double that the %.9g spelling denotes.
  char buf[64];
  const auto printed = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, kGoldenDigits);
  double rounded = 0.0;
  std::from_chars(buf, printed.ptr, rounded);
  return rounded;
}

namespace {

telemetry::Sample rounded(const telemetry::Sample& s) {
  telemetry::Sample r = s;
  for (double* field : {&r.t,      &r.x,         &r.y,         &r.z,          &r.roll,   &r.pitch,
                        &r.yaw,    &r.u,         &r.v,         &r.w,          &r.p,      &r.q,
                        &r.r,      &r.stern_cmd, &r.stern,     &r.rudder_cmd, &r.rudder, &r.thrust_cmd,
                        &r.thrust, &r.depth_ref, &r.pitch_cmd, &r.speed_ref}) {
    *field = round_for_golden(*field);
  }
  for (double& v : r.signals) v = round_for_golden(v);
  return r;
}

}  // namespace

telemetry::Telemetry golden_telemetry(const telemetry::Telemetry& full, double output_rate_hz) {
  if (!(output_rate_hz > 0.0)) throw std::invalid_argument("golden_telemetry: output rate must be positive");
  telemetry::Telemetry thin = full;
  thin.samples.clear();
  // Samples are recorded at exact multiples of the output period, so a stride in samples is a stride in time.
  const auto stride =
      static_cast<std::size_t>(std::max(1.0, std::round(kGoldenSamplePeriod * output_rate_hz)));
  for (std::size_t i = 0; i < full.samples.size(); i += stride)
    thin.samples.push_back(rounded(full.samples[i]));
  if (!full.samples.empty() && (full.samples.size() - 1) % stride != 0)
    thin.samples.push_back(rounded(full.samples.back()));
  for (auto& [name, value] : thin.gains) value = round_for_golden(value);
  return thin;
}

}  // namespace divesim::snapshot

// Every fuzz seed and every input a fuzzer ever crashed on, replayed through the fuzz targets'
// checks in the ordinary (and the sanitizer) build: a fixed crash stays fixed without clang. The
// seeds of each target are the ones scripts/ci-fuzz.sh starts from: the shipped files of its kind,
// tests/fuzz/corpus/<target>/ and tests/fuzz/regressions/<target>/.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/input_error.hpp"
#include "fuzz/fuzz_checks.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/vehicle_file.hpp"
#include "sim/command_source.hpp"
#include "sim/simulation.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != ".gitkeep") out.push_back(e.path());
  }
  return out;
}

// The seeds from assets/ (what a user starts from), the hand-made corpus and the saved crashes;
// the simulation target starts from the scenario target's corpus too.
std::vector<fs::path> inputs_for(const std::string& target, const fs::path& asset_dir) {
  const fs::path fuzz = fs::path(DIVESIM_SOURCE_DIR) / "tests" / "fuzz";
  std::vector<fs::path> dirs = {asset_dir, fuzz / "corpus" / target, fuzz / "regressions" / target};
  if (target == "sim") dirs.push_back(fuzz / "corpus" / "scenario");
  std::vector<fs::path> all;
  for (const fs::path& dir : dirs) {
    if (dir.empty()) continue;
    for (const auto& f : files_in(dir)) all.push_back(f);
  }
  return all;
}

template <typename Check>
void replay(const std::vector<fs::path>& inputs, Check check) {
  ASSERT_FALSE(inputs.empty()) << "no seeds found: the replay would prove nothing";
  for (const fs::path& input : inputs) {
    SCOPED_TRACE(input.string());
    const std::string text = testing::read_file(input);
    try {
      check(text);
    } catch (const fuzz::Finding& f) {
      ADD_FAILURE() << f.what;
    }
  }
}

TEST(FuzzReplay, ScenarioSeedsAndCrashes) {
  replay(inputs_for("scenario", testing::assets_dir() / "scenarios"), fuzz::check_scenario);
}

TEST(FuzzReplay, VehicleSeedsAndCrashes) {
  replay(inputs_for("vehicle", testing::assets_dir() / "vehicles"), fuzz::check_vehicle);
}

TEST(FuzzReplay, TelemetrySeedsAndCrashes) {
  replay(inputs_for("telemetry", {}), fuzz::check_telemetry);
}

// The simulation target's seeds: every shipped scenario, cut to the fuzz bound, runs to its end or
// to a located stop.
TEST(FuzzReplay, SimSeedsAndCrashes) {
  replay(inputs_for("sim", testing::assets_dir() / "scenarios"), fuzz::check_sim);
}

// What a check found in text: empty when it passed, else the Finding's text.
template <typename Check>
std::string finding_of(Check check, std::string_view text) {
  try {
    check(text);
  } catch (const fuzz::Finding& f) {
    return f.what;
  }
  return {};
}

// The real checks pass a valid input and a refused one (each shown to be what it is to the reader):
// refusal with InputError is not a finding, and acceptance is not one either.
TEST(FuzzReplay, ChecksPassValidAndRefusedInputs) {
  const std::string valid = testing::read_file(testing::shipped_scenario("default"));
  ASSERT_NO_THROW(fuzz::parse_scenario(valid));
  EXPECT_EQ(finding_of(fuzz::check_scenario, valid), "");
  EXPECT_EQ(finding_of(fuzz::check_sim, valid), "");
  EXPECT_THROW(fuzz::parse_scenario("duration_s = -1\n"), common::InputError);
  EXPECT_EQ(finding_of(fuzz::check_scenario, "duration_s = -1\n"), "");
  EXPECT_EQ(finding_of(fuzz::check_sim, "duration_s = -1\n"), "");
  const std::string telemetry =
      testing::read_file(fs::path(DIVESIM_SOURCE_DIR) / "tests/fuzz/corpus/telemetry/open_loop.csv");
  ASSERT_NO_THROW(fuzz::rewrite_telemetry(telemetry));
  EXPECT_EQ(finding_of(fuzz::check_telemetry, telemetry), "");
  EXPECT_THROW(fuzz::rewrite_telemetry("not a telemetry file"), common::InputError);
  EXPECT_EQ(finding_of(fuzz::check_telemetry, "not a telemetry file"), "");
}

// The checks themselves can fail: each invariant, given a reader that breaks it, is a finding. So
// the replays above would report a reader that misbehaved on a seed or a saved crash.
TEST(FuzzReplay, ChecksFindReadersThatMisbehave) {
  const std::string scenario = testing::read_file(testing::shipped_scenario("default"));
  const auto parse = [](std::string_view text) { return fuzz::parse_scenario(text); };
  // A writer whose resolved copy the reader refuses (a key it does not know) ...
  const auto unreadable = [](const scenario::Scenario& s) {
    return scenario::scenario_to_toml(s) + "\nunknown_key = 1\n";
  };
  EXPECT_THAT(
      finding_of([&](std::string_view t) { fuzz::check_scenario_with(t, parse, unreadable); }, scenario),
      StartsWith("an accepted scenario's resolved copy is refused: "));
  // ... one whose copy drifts: it prefixes the name at every write ...
  const auto drifting = [](const scenario::Scenario& s) {
    std::string resolved = scenario::scenario_to_toml(s);
    const auto at = resolved.find("\nname = \"");
    if (at != std::string::npos) resolved.insert(at + 9, "copy of ");
    return resolved;
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_scenario_with(t, parse, drifting); }, scenario),
            "an accepted scenario's resolved copy reloads differently: name");
  // ... and one that drops a key (the copy then reloads with its default): the oracle names the member.
  const auto dropping = [](std::string_view key) {
    return [key = std::string(key)](const scenario::Scenario& s) {
      std::string resolved = scenario::scenario_to_toml(s);
      const auto at = resolved.find("\n" + key + " = ");
      if (at != std::string::npos) resolved.erase(at + 1, resolved.find('\n', at + 1) - at);
      return resolved;
    };
  };
  const std::string seeded = std::regex_replace(scenario, std::regex("(^|\n)seed *= *[0-9]+"), "$1seed = 7");
  ASSERT_EQ(fuzz::parse_scenario(seeded).seed, 7u);
  EXPECT_EQ(
      finding_of([&](std::string_view t) { fuzz::check_scenario_with(t, parse, dropping("seed")); }, seeded),
      "an accepted scenario's resolved copy reloads differently: seed");
  const std::string remus = testing::read_file(testing::shipped_scenario("remus_pid_10m"));
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_scenario_with(t, parse, dropping("max_rpm")); },
                       remus),
            "");  // max_rpm left out reloads as the vehicle's: the same scenario
  EXPECT_EQ(
      finding_of([&](std::string_view t) { fuzz::check_scenario_with(t, parse, dropping("duration_s")); },
                 remus),
      "an accepted scenario's resolved copy reloads differently: duration");

  // Vehicle loaders that let a negative mass through and NaN through, for either family; a writer
  // that drops a key with a default, and one whose text the reader refuses.
  const auto load = [](const fs::path& path) { return scenario::load_vehicle_file(path); };
  const auto negative_mass = [](const fs::path& path) {
    scenario::VehicleDescription d = scenario::load_vehicle_file(path);
    d.params.mass = -d.params.mass;
    if (d.buildup) d.buildup->rho_rigid_body = -d.buildup->rho_rigid_body;
    return d;
  };
  const auto nan_mass = [](const fs::path& path) {
    scenario::VehicleDescription d = scenario::load_vehicle_file(path);
    d.params.mass = std::nan("");
    if (d.buildup) d.buildup->stern.area = std::nan("");
    return d;
  };
  const auto unreadable_vehicle = [](const scenario::VehicleDescription& d) {
    return scenario::vehicle_to_toml(d) + "\nunknown_key = 1\n";
  };
  const auto dropping_vehicle = [](const scenario::VehicleDescription& d) {
    std::string text = scenario::vehicle_to_toml(d);
    for (const char* key : {"\ncoriolis_form = ", "\nkinematic_viscosity_m2_s = "}) {
      const auto at = text.find(key);
      if (at != std::string::npos) text.erase(at + 1, text.find('\n', at + 1) - at);
    }
    return text;
  };
  struct Family {
    const char* file;
    const char* nan_finding;
    const char *non_default, *non_default_value;  // a key set away from its default, which the writer drops
    const char* dropped_member;
  };
  // INFANTE: NaN mass in the mass matrix; REMUS: the model computes its mass, a NaN fin area shows in
  // the acceleration.
  const Family families[] = {
      {"infante.toml", "an accepted vehicle has a non-finite mass matrix", "coriolis_form = \"totals\"",
       "coriolis_form = \"full_added_mass\"", "params.coriolis_form"},
      {"remus100.toml", "an accepted vehicle gives a non-finite acceleration",
       "kinematic_viscosity_m2_s = 1e-6", "kinematic_viscosity_m2_s = 1.2e-6", "buildup.water"}};
  const auto finding_with = [](const auto& loader, const auto& writer, const std::string& text) {
    return finding_of([&](std::string_view t) { fuzz::check_vehicle_with(t, loader, writer); }, text);
  };
  for (const Family& f : families) {
    SCOPED_TRACE(f.file);
    const std::string vehicle = testing::read_file(testing::assets_dir() / "vehicles" / f.file);
    EXPECT_EQ(finding_with(load, scenario::vehicle_to_toml, vehicle), "");
    EXPECT_EQ(finding_with(negative_mass, scenario::vehicle_to_toml, vehicle),
              "an accepted vehicle's mass matrix is not positive definite");
    EXPECT_EQ(finding_with(nan_mass, scenario::vehicle_to_toml, vehicle), f.nan_finding);
    const std::string changed = std::regex_replace(vehicle, std::regex(f.non_default), f.non_default_value);
    ASSERT_NE(changed, vehicle);
    EXPECT_EQ(finding_with(load, dropping_vehicle, changed),
              std::string("an accepted vehicle written back reads differently: ") + f.dropped_member);
    EXPECT_THAT(finding_with(load, unreadable_vehicle, vehicle),
                StartsWith("an accepted vehicle written back is refused: "));
  }

  // Telemetry writers that lose the last row at every write, that cannot write what was read, and
  // whose output the reader refuses.
  const std::string telemetry =
      testing::read_file(fs::path(DIVESIM_SOURCE_DIR) / "tests/fuzz/corpus/telemetry/open_loop.csv");
  const auto lossy = [](std::string_view text) {
    std::string csv = fuzz::rewrite_telemetry(text);
    csv.erase(csv.rfind('\n', csv.size() - 2) + 1);
    return csv;
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_telemetry_with(t, lossy); }, telemetry),
            "telemetry changes in a write-read round trip");
  const auto unwritable = [](std::string_view text) -> std::string {
    fuzz::rewrite_telemetry(text);
    throw std::invalid_argument("cannot write this");
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_telemetry_with(t, unwritable); }, telemetry),
            "accepted telemetry cannot be written back");
  const auto garbling = [](std::string_view text) {
    std::string csv = fuzz::rewrite_telemetry(text);
    csv.insert(csv.begin(), 'x');  // no longer the telemetry header line
    return csv;
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_telemetry_with(t, garbling); }, telemetry),
            "rewritten telemetry is refused");
}

// A command source that asks for a given stern-plane command from a given tick on (and otherwise
// the scenario's own commands), or throws there.
class SternFrom final : public sim::CommandSource {
 public:
  SternFrom(std::unique_ptr<sim::CommandSource> inner, std::int64_t tick, double stern, bool throws)
      : inner_(std::move(inner)), tick_(tick), stern_(stern), throws_(throws) {}
  std::string name() const override { return inner_->name(); }
  void reset() override { inner_->reset(); }
  sim::Command update(const sim::ControlInput& in) override {
    sim::Command c = inner_->update(in);
    if (in.tick >= tick_) {
      if (throws_) throw std::runtime_error("controller failure");
      c.actuators.stern = stern_;
    }
    return c;
  }

 private:
  std::unique_ptr<sim::CommandSource> inner_;
  std::int64_t tick_;
  double stern_;
  bool throws_;
};

sim::RunStatus run_with(const scenario::Scenario& s, double stern, bool throws, std::string* reason) {
  sim::Simulation simulation(s, std::make_unique<SternFrom>(sim::make_command_source(s), 3, stern, throws));
  const sim::RunStatus status = simulation.run();
  *reason = simulation.telemetry().stop_reason;
  return status;
}

// The simulation check fails on a run that throws; a controller's NaN command is a located stop
// (`divesim run` exit status 3) a physics tick later, not a finding.
TEST(FuzzReplay, SimCheckFindsRunsThatMisbehave) {
  const std::string text = testing::read_file(testing::shipped_scenario("fuzzy_mrac_10m"));
  const auto with = [](double stern, bool throws) {
    return [=](const scenario::Scenario& s) {
      return std::make_unique<sim::Simulation>(
          s, std::make_unique<SternFrom>(sim::make_command_source(s), 3, stern, throws));
    };
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_sim_with(t, with(0.1, false)); }, text), "");
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_sim_with(t, with(0.1, true)); }, text),
            "an accepted scenario's run throws: controller failure");
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_sim_with(t, with(std::nan(""), false)); }, text),
            "");
  scenario::Scenario s = fuzz::parse_scenario(text);
  ASSERT_TRUE(fuzz::bound_for_fuzzing(s));
  std::string reason;
  EXPECT_EQ(run_with(s, std::nan(""), false, &reason), sim::RunStatus::Failed);
  EXPECT_THAT(reason, StartsWith("non-finite state at t = "));
  EXPECT_THAT(reason, HasSubstr("; last finite eta = ["));
}

// The fuzz bound: at most kSimMaxTime of simulated time, kSimMaxSteps physics steps, whole control ticks.
TEST(FuzzReplay, SimBoundCutsTheRun) {
  scenario::Scenario s = fuzz::parse_scenario(testing::read_file(testing::shipped_scenario("default")));
  const double period = s.control_period();
  ASSERT_TRUE(fuzz::bound_for_fuzzing(s));
  EXPECT_LE(s.duration, fuzz::kSimMaxTime);
  EXPECT_LE(s.control_ticks * s.physics.physics_steps_per_control, fuzz::kSimMaxSteps);
  EXPECT_GE(s.control_ticks, 1);
  EXPECT_EQ(s.duration, static_cast<double>(s.control_ticks) * period);
  scenario::Scenario coarse = s;
  coarse.physics.physics_steps_per_control = fuzz::kSimMaxSteps + 1;
  EXPECT_FALSE(fuzz::bound_for_fuzzing(coarse));
}

}  // namespace
}  // namespace divesim

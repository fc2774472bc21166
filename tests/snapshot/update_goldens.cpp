// divesim_update_goldens [SCENARIO...]: regenerates the snapshot goldens on purpose (the CMake target
// update-goldens and scripts/update-goldens.sh run it). For each shipped scenario (or the named ones) it
// simulates the real scenario, then writes tests/snapshot/golden/<name>/{telemetry.csv, metrics.csv,
// <camera>_t<s>.png}; with no names it also deletes the goldens of scenarios that no longer ship, and
// records the source commit and the GL renderer in golden/PROVENANCE.txt.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

#include "common/atomic_file.hpp"
#include "golden_frames.hpp"
#include "metrics_table.hpp"
#include "render/image_file.hpp"
#include "snapshot_paths.hpp"
#include "snapshot_run.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace divesim::snapshot {
namespace {

std::string command_output(const std::string& command) {
  std::string out;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
    ::pclose(pipe);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

void write_golden(const std::filesystem::path& file) {
  const scenario::Scenario scenario = load_snapshot_scenario(file);
  const SnapshotRun run = run_snapshot(scenario);
  const auto dir = golden_dir(scenario.name);
  std::filesystem::remove_all(dir);  // no stale frame survives a change of the plan
  std::filesystem::create_directories(dir);
  telemetry::write_telemetry_csv(golden_telemetry(run.telemetry, scenario.physics.output_rate),
                                 dir / "telemetry.csv");
  common::write_atomically(dir / "metrics.csv", metrics_csv(metrics_table(run.metrics)));
  std::string frames;
  for (const auto& plan : frame_plan(scenario.duration)) {
    const RgbImage image = render_golden_frame(scenario, run.telemetry, plan);
    render::write_png(dir / (plan.name + ".png"), image.width, image.height, image.rgb);
    frames += " " + plan.name + ".png";
  }
  std::cout << scenario.name << ": telemetry.csv metrics.csv" << frames << " ("
            << (run.telemetry.complete ? "complete" : "STOPPED EARLY: " + run.telemetry.stop_reason) << ")\n";
}

int update(int argc, char** argv) {
  const std::set<std::string> wanted(argv + 1, argv + argc);
  std::set<std::string> shipped;
  std::set<std::string> done;
  for (const auto& file : shipped_scenarios()) {
    const std::string name = file.stem().string();
    shipped.insert(name);
    if (!wanted.empty() && !wanted.count(name)) continue;
    write_golden(file);
    done.insert(name);
  }
  for (const auto& name : wanted) {
    if (!done.count(name)) {
      std::cerr << "divesim_update_goldens: no scenario '" << name << "' in assets/scenarios\n";
      return 2;
    }
  }
  if (!wanted.empty()) return 0;
  for (const auto& name : golden_scenarios()) {
    if (!shipped.count(name)) {
      std::filesystem::remove_all(golden_dir(name));
      std::cout << name << ": golden removed (the scenario no longer ships)\n";
    }
  }
  const std::string src = DIVESIM_SOURCE_DIR;
  std::ostringstream provenance;
  provenance << "commit: " << command_output("git -C '" + src + "' rev-parse HEAD") << "\n"
             << "uncommitted changes under engine/ assets/ shaders/: "
             << (command_output("git -C '" + src + "' status --porcelain -- engine assets shaders").empty()
                     ? "no"
                     : "yes")
             << "\n"
             << "gl renderer: " << ensure_offscreen_gl() << "\n"
             << "platform: " << command_output(". /etc/os-release && echo \"$PRETTY_NAME\"") << ", "
             << command_output("uname -m") << "\n";
  common::write_atomically(golden_root() / "PROVENANCE.txt", provenance.str());
  std::cout << "goldens in " << golden_root().string() << "\n" << provenance.str();
  return 0;
}

}  // namespace
}  // namespace divesim::snapshot

int main(int argc, char** argv) {
  try {
    return divesim::snapshot::update(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "divesim_update_goldens: " << e.what() << "\n";
    return 1;
  }
}

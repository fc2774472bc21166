// divesim linearize SCENARIO [-o DIR] [--no-figure]: the scenario's vehicle linearised at its speed
// and depth (sim/linear_analysis.hpp): the trim, the transfer functions stern -> pitch, stern -> depth
// and rudder -> yaw rate with gains, poles and zeros, the margins of a linear controller's loops.
// Writes DIR/linearization.json and, through the graphics module (loaded for that step only),
// DIR/bode.png.
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/number_format.hpp"
#include "model/loop_margins.hpp"
#include "render/bode_plot_data.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/linear_analysis.hpp"
#ifdef DIVESIM_HAVE_RENDER
#include "app/graphics_module.hpp"
#endif

namespace divesim::app {
namespace {

struct LinearizeOptions {
  std::string scenario;
  std::string output;
  bool no_figure = false;
};

constexpr const char* kBodeFile = "bode.png";

render::BodeCurve curve(const std::string& label, const model::TransferFunction& tf, double lo, double hi,
                        bool dashed = false) {
  render::BodeCurve c;
  c.label = label;
  c.dashed = dashed;
  c.omega = model::log_frequencies(lo, hi, 400);
  for (double w : c.omega) {
    c.magnitude_db.push_back(tf.magnitude_db(w));
    c.phase_deg.push_back(tf.phase_deg(w));
  }
  return c;
}

render::BodeFigure bode_figure(const sim::LinearAnalysis& a) {
  render::BodeFigure f;
  f.title = "Bode plots \xE2\x80\x94 " + a.scenario + " at u = " + common::format_number(a.speed) + " m/s";
  f.caption = "divesim linearize " + a.scenario + " (plant " + a.plant + "): linearised at the trim";
  f.omega_lo = a.omega_lo;
  f.omega_hi = a.omega_hi;
  render::BodeColumn plant;
  plant.title = "plant";
  for (const auto& t : a.transfers)
    plant.curves.push_back(curve(t.label + " (" + t.unit + ")", t.tf, a.omega_lo, a.omega_hi));
  if (a.thesis_comparison.size() == 2 && a.plant != "thesis_tf") {
    plant.curves.push_back(
        curve("theta/delta_s thesis eq. 3.6", a.thesis_comparison[1].tf, a.omega_lo, a.omega_hi, true));
  } else if (a.thesis_comparison.size() == 2) {
    plant.curves.push_back(
        curve("theta/delta_s force model", a.thesis_comparison[0].tf, a.omega_lo, a.omega_hi, true));
  }
  f.columns.push_back(plant);
  if (!a.loops.empty()) {
    render::BodeColumn loops;
    loops.title = "open loops L(s) of " + a.controller;
    for (std::size_t i = 0; i < a.loops.size(); ++i) {
      const auto& l = a.loops[i];
      loops.curves.push_back(curve(l.name + " loop", l.open_loop, a.omega_lo, a.omega_hi));
      char text[96];
      if (l.margins.gain_crossover) {
        std::snprintf(text, sizeof text, "%s: \xCF\x89gc %.3g rad/s, PM %.1f\xC2\xB0", l.name.c_str(),
                      *l.margins.gain_crossover, l.margins.phase_margin.value_or(NAN));
        loops.markers.push_back({text, *l.margins.gain_crossover, i});
      }
      if (l.margins.phase_crossover) {
        std::snprintf(text, sizeof text, "%s: \xCF\x89pc %.3g rad/s, GM %.1f dB", l.name.c_str(),
                      *l.margins.phase_crossover, l.margins.gain_margin.value_or(NAN));
        loops.markers.push_back({text, *l.margins.phase_crossover, i});
      }
    }
    f.columns.push_back(loops);
  }
  return f;
}

// DIR/bode.png through the graphics module; false (the message printed) when it cannot be loaded.
bool write_bode(const std::filesystem::path& file, const sim::LinearAnalysis& a) {
#ifdef DIVESIM_HAVE_RENDER
  const GraphicsModule* module = load_graphics_module("linearize");
  if (module == nullptr) return false;
  module->write_bode_figure(file, bode_figure(a));
  return true;
#else
  (void)file, (void)a;
  std::cerr << "divesim linearize: no Bode figure: this build has no rendering (DIVESIM_RENDER=OFF)\n";
  return false;
#endif
}

void run(const LinearizeOptions& opt) {
  const scenario::Scenario scenario = scenario::load_scenario(resolve_scenario(opt.scenario));
  const std::filesystem::path dir = output_dir(opt.output, scenario.name);
  sim::LinearAnalysis analysis;
  try {
    analysis = sim::analyse_linear(scenario);
  } catch (const std::invalid_argument& e) {
    bad_input("linearize", e.what());
  }
  try {
    common::ensure_writable_directory(dir);
  } catch (const common::OutputError& e) {
    bad_input("linearize", e.what());
  }
  std::cout << sim::linear_analysis_text(analysis);
  const bool figure = !opt.no_figure && write_bode(dir / kBodeFile, analysis);
  common::write_atomically(dir / "linearization.json",
                           sim::linear_analysis_json(analysis, figure ? kBodeFile : ""));
  std::cout << "\noutputs " << (dir / "linearization.json").string()
            << (figure ? ", " + (dir / kBodeFile).string() : std::string()) << "\n";
  if (!opt.no_figure && !figure) throw Exit(kExitFailure);
}

}  // namespace

void register_linearize(CLI::App& app) {
  auto opt = std::make_shared<LinearizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "linearize",
      "Trim and linearise a scenario's vehicle at its speed: transfer functions stern -> pitch, stern -> "
      "depth, "
      "rudder -> yaw rate, a linear controller's margins; DIR/linearization.json and DIR/bode.png");
  cmd->add_option("scenario", opt->scenario,
                  "scenario file, or the name of a shipped one (see `divesim scenarios`)")
      ->required();
  cmd->add_option("-o,--output", opt->output, kOutputHelp);
  cmd->add_flag(
      "--no-figure", opt->no_figure,
      "no bode.png (then no graphics library is loaded; linearization.json says \"bode_png\": null)");
  cmd->footer(
      "The trim (thrust, or rpm for a propeller vehicle; stern and rudder angles; pitch) solves nu_dot = 0 "
      "in\n"
      "straight, level flight at the scenario's speed ([reference] speed_m_s, else the initial surge speed)\n"
      "with the vehicle's own force model; the linearisation is by central differences of the same model at\n"
      "the trim, the surge speed held (the speed hold's job). For [physics] plant = \"thesis_tf\" the\n"
      "transfer functions are the thesis' eq. 3.6 as printed. An INFANTE (coefficient) vehicle's\n"
      "theta/delta_s is printed beside eq. 3.6. Margins are given for the cascade PID (pid: pitch and depth\n"
      "loops; pitch_pid and fuzzy_pid: pitch loop), with the stern plane's lag in the loop.");
  cmd->callback([opt] { run(*opt); });
}

}  // namespace divesim::app

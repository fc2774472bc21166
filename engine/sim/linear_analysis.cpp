#include "sim/linear_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/json_string.hpp"
#include "common/units.hpp"
#include "control/pid_loops.hpp"
#include "model/component_buildup.hpp"
#include "model/hydrodynamics.hpp"
#include "physics/thesis_tf_plant.hpp"
#include "sim/closed_loop_source.hpp"
#include "sim/surroundings.hpp"

namespace divesim::sim {
namespace {

using model::TransferFunction;

// The thesis' eq. 3.6 as printed: s theta/delta_s = (b1 s + b0)/((s + p1)(s + p2)), so
// theta/delta_s has a free integrator; z_dot = -u sin(theta) gives z/delta_s = -U theta/delta_s.
TransferFunction thesis_pitch() {
  using P = physics::ThesisTfPlant;
  TransferFunction tf;
  tf.num = model::Polynomial(2);
  tf.num << P::kB1, P::kB0;
  tf.den = model::poly_from_roots({-P::kPole1, -P::kPole2, 0.0});
  return tf;
}

constexpr const char* kThesisSource = "thesis eq. 3.6 as printed (the thesis_tf plant)";

std::optional<double> param(control::Controller& c, const std::string& name) {
  for (const auto& p : c.parameters()) {
    if (p.name == name) return c.get(name);
  }
  return std::nullopt;
}

// The margins of the controller's linear loops: a PitchPidLaw pitch loop (parameters K_p, K_d,
// K_i, schedule_gains, u_ref, at the top level or under "inner.") and the PidDepth depth loop over
// it (K_pz, K_pz_fast, K_iz).
void add_loops(LinearAnalysis& a, const scenario::Scenario& s, const NamedTransfer* pitch,
               const NamedTransfer* depth) {
  if (!s.control) {
    a.loops_note = "open loop ([[schedule]]): no controller, no margins";
    return;
  }
  ClosedLoopSource source(s);
  control::Controller& c = source.controller();
  std::string prefix;
  if (!param(c, "K_p") && param(c, "inner.K_p")) prefix = "inner.";
  const auto kp = param(c, prefix + "K_p"), kd = param(c, prefix + "K_d"), ki = param(c, prefix + "K_i");
  if (!kp || !kd || !ki || pitch == nullptr) {
    a.loops_note = "controller " + a.controller +
                   " is not linear (adaptive, fuzzy or backstepping): no gain or phase margins";
    return;
  }
  control::PitchPidGains g{*kp, *kd, *ki, 1.0};
  if (param(c, prefix + "schedule_gains").value_or(0.0) != 0.0) {
    const double u_ref = param(c, prefix + "u_ref").value_or(a.speed);
    g.scale = (u_ref / a.speed) * (u_ref / a.speed);
  }
  const double lag = s.actuators.limits.stern.lag;
  char gains[160];
  std::snprintf(gains, sizeof gains, "K_p %.4g, K_d %.4g s, K_i %.4g 1/s, x %.4g gain schedule", g.K_p, g.K_d,
                g.K_i, g.scale);
  LoopAnalysis inner{"pitch",
                     std::string("pitch PID loop (") + gains +
                         "), broken at the pitch error, stern-plane lag " + common::format_number(lag) +
                         " s included",
                     control::pitch_pid_open_loop(pitch->tf, g, lag),
                     {}};
  a.loops.push_back(inner);
  const auto kpz = param(c, "K_pz"), kpz_fast = param(c, "K_pz_fast"), kiz = param(c, "K_iz");
  if (kpz && kpz_fast && kiz && depth != nullptr) {
    // PidDepth blends K_pz to K_pz_fast between 0.5 and 1 m/s.
    const double blend = std::clamp((a.speed - 0.5) / 0.5, 0.0, 1.0);
    const control::DepthPiGains outer{*kpz + blend * (*kpz_fast - *kpz), *kiz};
    std::snprintf(gains, sizeof gains, "K_pz %.4g rad/m, K_iz %.4g rad/(m s)", outer.K_pz, outer.K_iz);
    a.loops.push_back(
        {"depth",
         std::string("depth PI loop (") + gains + ") over the closed pitch loop, broken at the depth error",
         control::depth_pi_open_loop(pitch->tf, depth->tf, g, outer, lag),
         {}});
  } else if (!prefix.empty()) {
    a.loops_note = "the outer loop of " + a.controller + " is not linear: margins of its pitch loop only";
  }
}

std::string json_complex_list(const std::vector<std::complex<double>>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    out += (i ? ", " : "");
    out += "{\"re\": " + common::json_number(v[i].real()) + ", \"im\": " + common::json_number(v[i].imag()) +
           "}";
  }
  return out + "]";
}

std::string json_poly(const model::Polynomial& p) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < p.size(); ++i) out += (i ? ", " : "") + common::json_number(p(i));
  return out + "]";
}

std::string json_optional(const std::optional<double>& v) {
  return v ? common::json_number(*v) : "null";
}

std::string json_tf(const TransferFunction& tf, const std::string& indent) {
  return "{\n" + indent + "  \"numerator\": " + json_poly(tf.num) + ",\n" + indent +
         "  \"denominator\": " + json_poly(tf.den) + ",\n" + indent +
         "  \"gain\": " + common::json_number(tf.gain()) + ",\n" + indent +
         "  \"dc_gain\": " + json_optional(tf.dc_gain()) + ",\n" + indent +
         "  \"integrators\": " + std::to_string(tf.integrators()) + ",\n" + indent +
         "  \"zeros\": " + json_complex_list(tf.zeros()) + ",\n" + indent +
         "  \"poles\": " + json_complex_list(tf.poles()) + "\n" + indent + "}";
}

std::string json_named(const NamedTransfer& t, const std::string& indent) {
  return "{\"name\": " + common::json_string(t.name) + ", \"label\": " + common::json_string(t.label) +
         ", \"unit\": " + common::json_string(t.unit) + ", \"source\": " + common::json_string(t.source) +
         ",\n" + indent + " \"transfer_function\": " + json_tf(t.tf, indent + " ") + "}";
}

std::string number(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  if (std::abs(v) < 1e-12) v = 0.0;  // round-off of a trim value that is zero
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  std::string s = buf;
  return s == "-0" ? "0" : s;
}

std::string complex_text(const std::complex<double>& c) {
  if (c.imag() == 0.0) return number(c.real());
  return number(c.real()) + (c.imag() < 0 ? " - " : " + ") + number(std::abs(c.imag())) + "j";
}

std::string roots_text(const std::vector<std::complex<double>>& roots) {
  if (roots.empty()) return "none";
  std::string out;
  for (std::size_t i = 0; i < roots.size(); ++i) out += (i ? ", " : "") + complex_text(roots[i]);
  return out;
}

std::string poly_text(const model::Polynomial& p, int digits) {
  std::string out;
  const Eigen::Index n = p.size() - 1;
  for (Eigen::Index i = 0; i <= n; ++i) {
    const double c = p(i);
    if (c == 0.0 && n > 0) continue;
    const Eigen::Index power = n - i;
    const bool unit = std::abs(std::abs(c) - 1.0) < 1e-12 && power > 0;
    std::string term = unit ? "" : number(std::abs(c), digits);
    if (power > 0) {
      if (!unit) term += ' ';
      term += 's';
      if (power > 1) term += '^' + std::to_string(power);
    }
    if (out.empty()) {
      out = (c < 0 ? "-" : "") + term;
    } else {
      out += (c < 0 ? " - " : " + ") + term;
    }
  }
  return out.empty() ? "0" : out;
}

std::string pad(std::string s, std::size_t width) {
  // Width in characters of UTF-8 text (continuation bytes do not count).
  std::size_t chars = 0;
  for (char ch : s) chars += (static_cast<unsigned char>(ch) & 0xC0) != 0x80 ? 1 : 0;
  if (chars < width) s.append(width - chars, ' ');
  return s;
}

}  // namespace

std::string format_transfer_function(const TransferFunction& tf, int digits) {
  return "(" + poly_text(tf.num, digits) + ")/(" + poly_text(tf.den, digits) + ")";
}

LinearAnalysis analyse_linear(const scenario::Scenario& s) {
  LinearAnalysis a;
  a.scenario = s.name;
  a.vehicle = s.vehicle.file.filename().string();
  a.plant = s.physics.plant;
  a.controller = s.control ? s.control->controller : "";
  a.speed = s.reference.speed.value_or(s.initial.state.nu[0]);
  a.depth = s.initial.state.eta[2];
  if (!(a.speed > 0.0))
    throw std::invalid_argument(
        "linearize: the scenario's surge speed is " + common::format_number(a.speed) +
        " m/s: a trim needs forward speed ([reference] speed_m_s or [initial] velocity_m_s)");
  const model::VehicleParams params = plant_parameters(s);
  std::unique_ptr<model::VehicleModel> vehicle;
  double propulsion_max = 1e5;  // [N]: far beyond any thrust limit; the trim reports what it needs
  if (s.vehicle.buildup) {
    vehicle = std::make_unique<model::ComponentBuildup>(*s.vehicle.buildup);
    a.propulsion = model::Propulsion::Rpm;
    propulsion_max = s.vehicle.buildup->propeller.max_rpm;
    a.model = "component build-up (ComponentBuildup)";
  } else {
    vehicle = std::make_unique<model::Hydrodynamics>(params);
    a.model = "coefficient tables (Hydrodynamics)";
  }
  a.trim = model::find_trim(*vehicle, a.speed, a.depth, a.propulsion, propulsion_max);
  const std::string force_source = "central differences of the " + a.model + " force model at the trim";
  const model::DivePlaneLinear dive = model::linearize_dive_plane(*vehicle, a.trim);
  const model::LateralLinear lateral = model::linearize_lateral(*vehicle, a.trim);
  const NamedTransfer model_pitch{"stern_to_pitch", "theta/delta_s", "rad/rad", force_source,
                                  model::stern_to_pitch(dive)};
  if (a.plant == "thesis_tf") {
    const TransferFunction pitch = thesis_pitch();
    a.transfers.push_back({"stern_to_pitch", "theta/delta_s", "rad/rad", kThesisSource, pitch});
    a.transfers.push_back({"stern_to_depth", "z/delta_s", "m/rad",
                           kThesisSource + std::string(", z_dot = -U theta"), pitch * -a.speed});
    a.loops_note = "the thesis_tf plant ignores the rudder: no rudder -> yaw rate";
  } else {
    a.transfers.push_back(model_pitch);
    a.transfers.push_back(
        {"stern_to_depth", "z/delta_s", "m/rad", force_source, model::stern_to_depth(dive)});
    a.transfers.push_back(
        {"rudder_to_yaw_rate", "r/delta_r", "(rad/s)/rad", force_source, model::rudder_to_yaw_rate(lateral)});
  }
  if (s.vehicle.coefficients()) {
    a.thesis_comparison.push_back(model_pitch);
    a.thesis_comparison.push_back(
        {"stern_to_pitch", "theta/delta_s", "rad/rad", kThesisSource, thesis_pitch()});
  }
  const std::string rudder_note = a.loops_note;
  a.loops_note.clear();
  add_loops(a, s, &a.transfers[0], &a.transfers[1]);
  if (!rudder_note.empty())
    a.loops_note = a.loops_note.empty() ? rudder_note : a.loops_note + "; " + rudder_note;

  std::vector<TransferFunction> all;
  for (const auto& t : a.transfers) all.push_back(t.tf);
  for (const auto& t : a.thesis_comparison) all.push_back(t.tf);
  for (const auto& l : a.loops) all.push_back(l.open_loop);
  std::tie(a.omega_lo, a.omega_hi) = model::bode_range(all);
  for (auto& l : a.loops) l.margins = model::loop_margins(l.open_loop, a.omega_lo, a.omega_hi);
  return a;
}

std::string linear_analysis_json(const LinearAnalysis& a, const std::string& bode_png) {
  const model::Trim& t = a.trim;
  std::string j = "{\n";
  j += "  \"scenario\": " + common::json_string(a.scenario) + ",\n";
  j += "  \"vehicle\": " + common::json_string(a.vehicle) + ",\n";
  j += "  \"model\": " + common::json_string(a.model) + ",\n";
  j += "  \"plant\": " + common::json_string(a.plant) + ",\n";
  j += "  \"speed_m_s\": " + common::json_number(a.speed) + ",\n";
  j += "  \"depth_m\": " + common::json_number(a.depth) + ",\n";
  j += "  \"trim\": {\n";
  j += "    \"converged\": " + std::string(t.converged ? "true" : "false") + ",\n";
  j += "    \"residual\": " + common::json_number(t.residual) + ",\n";
  if (a.propulsion == model::Propulsion::Rpm) {
    j += "    \"propeller_rpm\": " + common::json_number(t.act.propeller_rpm) + ",\n";
  } else {
    j += "    \"thrust_N\": " + common::json_number(t.act.thrust) + ",\n";
  }
  j += "    \"stern_rad\": " + common::json_number(t.act.stern) + ",\n";
  j += "    \"stern_deg\": " + common::json_number(common::rad_to_deg(t.act.stern)) + ",\n";
  j += "    \"rudder_rad\": " + common::json_number(t.act.rudder) + ",\n";
  j += "    \"rudder_deg\": " + common::json_number(common::rad_to_deg(t.act.rudder)) + ",\n";
  j += "    \"pitch_rad\": " + common::json_number(t.pitch) + ",\n";
  j += "    \"pitch_deg\": " + common::json_number(common::rad_to_deg(t.pitch)) + ",\n";
  j += "    \"roll_rad\": " + common::json_number(t.roll) + ",\n";
  j += "    \"heave_m_s\": " + common::json_number(t.heave) + ",\n";
  j += "    \"sway_m_s\": " + common::json_number(t.sway) + "\n";
  j += "  },\n";
  j += "  \"transfer_functions\": [";
  for (std::size_t i = 0; i < a.transfers.size(); ++i)
    j += std::string(i ? "," : "") + "\n    " + json_named(a.transfers[i], "    ");
  j += "\n  ],\n";
  j += "  \"thesis_comparison\": ";
  if (a.thesis_comparison.size() == 2) {
    j += "{\n    \"force_model\": " + json_named(a.thesis_comparison[0], "    ") +
         ",\n    \"thesis_eq_3_6\": " + json_named(a.thesis_comparison[1], "    ") + "\n  },\n";
  } else {
    j += "null,\n";
  }
  j += "  \"controller\": " +
       (a.controller.empty() ? std::string("null") : common::json_string(a.controller)) + ",\n";
  j += "  \"loops\": [";
  for (std::size_t i = 0; i < a.loops.size(); ++i) {
    const LoopAnalysis& l = a.loops[i];
    j += std::string(i ? "," : "") + "\n    {\"name\": " + common::json_string(l.name) +
         ", \"label\": " + common::json_string(l.label) + ",\n";
    j += "     \"gain_crossover_rad_s\": " + json_optional(l.margins.gain_crossover) + ",\n";
    j += "     \"phase_margin_deg\": " + json_optional(l.margins.phase_margin) + ",\n";
    j += "     \"phase_crossover_rad_s\": " + json_optional(l.margins.phase_crossover) + ",\n";
    j += "     \"gain_margin_db\": " + json_optional(l.margins.gain_margin) + ",\n";
    j += "     \"open_loop\": " + json_tf(l.open_loop, "     ") + "}";
  }
  j += "\n  ],\n";
  j += "  \"loops_note\": " + common::json_string(a.loops_note) + ",\n";
  j += "  \"bode_range_rad_s\": [" + common::json_number(a.omega_lo) + ", " +
       common::json_number(a.omega_hi) + "],\n";
  j += "  \"bode_png\": " + (bode_png.empty() ? std::string("null") : common::json_string(bode_png)) + "\n";
  j += "}\n";
  return j;
}

std::string linear_analysis_text(const LinearAnalysis& a) {
  const model::Trim& t = a.trim;
  std::string out = "scenario " + a.scenario + ": vehicle " + a.vehicle + " (" + a.model + "), plant " +
                    a.plant + ", u = " + number(a.speed) + " m/s, z = " + number(a.depth) + " m\n";
  out +=
      "trim" + std::string(t.converged ? "" : " (NOT converged, residual " + number(t.residual) + ")") + ": ";
  out += a.propulsion == model::Propulsion::Rpm ? "propeller " + number(t.act.propeller_rpm, 5) + " rpm"
                                                : "thrust " + number(t.act.thrust, 5) + " N";
  out += ", stern " + number(common::rad_to_deg(t.act.stern)) + " deg, rudder " +
         number(common::rad_to_deg(t.act.rudder)) + " deg, pitch " + number(common::rad_to_deg(t.pitch)) +
         " deg, roll " + number(common::rad_to_deg(t.roll)) + " deg, w " + number(t.heave) + " m/s\n";
  for (const auto& n : a.transfers) {
    const auto dc = n.tf.dc_gain();
    out += "\n" + n.name + "  " + n.label + " = " + format_transfer_function(n.tf) + "\n";
    out += "  gain " + number(n.tf.gain()) + ", DC gain " +
           (dc ? number(*dc) + " " + n.unit
               : "infinite (" + std::to_string(n.tf.integrators()) + " integrator)") +
           "\n";
    out += "  poles " + roots_text(n.tf.poles()) + "\n  zeros " + roots_text(n.tf.zeros()) + "\n";
    out += "  from " + n.source + "\n";
  }
  if (a.thesis_comparison.size() == 2) {
    const auto& m = a.thesis_comparison[0].tf;
    const auto& th = a.thesis_comparison[1].tf;
    const std::size_t w = 44;
    out += "\ntheta/delta_s at u = " + number(a.speed) + " m/s, side by side:\n";
    out += "  " + pad("", 10) + pad("force model (docs/model.md §1.5)", w) + "thesis eq. 3.6 as printed\n";
    out += "  " + pad("numerator", 10) + pad(poly_text(m.num, 4), w) + poly_text(th.num, 6) + "\n";
    out += "  " + pad("denom.", 10) + pad(poly_text(m.den, 5), w) + poly_text(th.den, 6) + "\n";
    const auto mdc = m.dc_gain(), tdc = th.dc_gain();
    out += "  " + pad("DC gain", 10) + pad(mdc ? number(*mdc) : "infinite", w) +
           (tdc ? number(*tdc) : "infinite (free integrator)") + "\n";
    out += "  " + pad("poles", 10) + pad(roots_text(m.poles()), w) + roots_text(th.poles()) + "\n";
    out += "  " + pad("zeros", 10) + pad(roots_text(m.zeros()), w) + roots_text(th.zeros()) + "\n";
  }
  out += "\n";
  for (const auto& l : a.loops) {
    const auto& mg = l.margins;
    out += "loop " + l.name + " (" + l.label + "):\n  L(s) = " + format_transfer_function(l.open_loop) + "\n";
    out += "  gain crossover " +
           (mg.gain_crossover ? number(*mg.gain_crossover) + " rad/s" : std::string("none")) +
           ", phase margin " + (mg.phase_margin ? number(*mg.phase_margin, 3) + " deg" : std::string("-")) +
           "\n";
    out += "  phase crossover " +
           (mg.phase_crossover ? number(*mg.phase_crossover) + " rad/s" : std::string("none")) +
           ", gain margin " +
           (mg.gain_margin ? number(*mg.gain_margin, 3) + " dB" : std::string("infinite")) + "\n";
  }
  if (!a.loops_note.empty()) out += a.loops_note + "\n";
  return out;
}

}  // namespace divesim::sim

#include "world/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>

#include "common/suggest.hpp"

namespace divesim::world {

namespace {
using model::HydroCoefficients;
using model::VehicleParams;

struct Entry {
  std::string_view name;
  std::function<double&(VehicleParams&)> ref;
  bool must_be_positive = false;
};

#define DIVESIM_HYDRO(field)                                                          \
  Entry {                                                                             \
    "hydro." #field, [](VehicleParams& v) -> double& { return v.hydro.field; }, false \
  }

const std::vector<Entry>& table() {
  static const std::vector<Entry> t = {
      {"mass", [](VehicleParams& v) -> double& { return v.mass; }, true},
      {"inertia.x", [](VehicleParams& v) -> double& { return v.inertia.x(); }, true},
      {"inertia.y", [](VehicleParams& v) -> double& { return v.inertia.y(); }, true},
      {"inertia.z", [](VehicleParams& v) -> double& { return v.inertia.z(); }, true},
      {"r_G.x", [](VehicleParams& v) -> double& { return v.r_G.x(); }, false},
      {"r_G.y", [](VehicleParams& v) -> double& { return v.r_G.y(); }, false},
      {"r_G.z", [](VehicleParams& v) -> double& { return v.r_G.z(); }, false},
      {"r_B.x", [](VehicleParams& v) -> double& { return v.r_B.x(); }, false},
      {"r_B.y", [](VehicleParams& v) -> double& { return v.r_B.y(); }, false},
      {"r_B.z", [](VehicleParams& v) -> double& { return v.r_B.z(); }, false},
      {"delta_weight", [](VehicleParams& v) -> double& { return v.delta_weight; }, false},
      {"length", [](VehicleParams& v) -> double& { return v.length; }, true},
      {"water_density", [](VehicleParams& v) -> double& { return v.water_density; }, true},
      {"fins.stall_angle", [](VehicleParams& v) -> double& { return v.fins.stall_angle; }, true},
      DIVESIM_HYDRO(X_udot),
      DIVESIM_HYDRO(Y_vdot),
      DIVESIM_HYDRO(Y_rdot),
      DIVESIM_HYDRO(Z_wdot),
      DIVESIM_HYDRO(Z_qdot),
      DIVESIM_HYDRO(K_pdot),
      DIVESIM_HYDRO(M_wdot),
      DIVESIM_HYDRO(M_qdot),
      DIVESIM_HYDRO(N_vdot),
      DIVESIM_HYDRO(N_rdot),
      DIVESIM_HYDRO(X_uu),
      DIVESIM_HYDRO(X_ww),
      DIVESIM_HYDRO(X_vv),
      DIVESIM_HYDRO(X_qq),
      DIVESIM_HYDRO(X_rr),
      DIVESIM_HYDRO(X_wq),
      DIVESIM_HYDRO(Y_uv),
      DIVESIM_HYDRO(Y_ur),
      DIVESIM_HYDRO(Y_vv),
      DIVESIM_HYDRO(Y_rr),
      DIVESIM_HYDRO(N_uv),
      DIVESIM_HYDRO(N_ur),
      DIVESIM_HYDRO(N_vv),
      DIVESIM_HYDRO(N_rr),
      DIVESIM_HYDRO(Z_uw),
      DIVESIM_HYDRO(Z_uq),
      DIVESIM_HYDRO(Z_ww),
      DIVESIM_HYDRO(M_uw),
      DIVESIM_HYDRO(M_uq),
      DIVESIM_HYDRO(M_qq),
      DIVESIM_HYDRO(K_p),
      DIVESIM_HYDRO(K_pp),
      DIVESIM_HYDRO(Z_ds),
      DIVESIM_HYDRO(M_ds),
      DIVESIM_HYDRO(Y_dr),
      DIVESIM_HYDRO(N_dr),
      DIVESIM_HYDRO(X_dsds),
      DIVESIM_HYDRO(X_drdr),
      DIVESIM_HYDRO(X_wds),
      DIVESIM_HYDRO(X_qds),
  };
  return t;
}
#undef DIVESIM_HYDRO

constexpr std::string_view kZq = "hydro.Z_qdot", kMw = "hydro.M_wdot";

const Entry& find_entry(std::string_view name) {
  for (const Entry& e : table())
    if (e.name == name) return e;
  const std::vector<std::string> names = parameter_names();
  throw std::invalid_argument("uncertainty: unknown parameter '" + std::string(name) + "'" +
                              common::did_you_mean(name, names));
}

double draw(const Perturbation& p, Rng& rng) {
  if (p.distribution == PerturbationDistribution::Uniform) return uniform_symmetric(rng);
  // Truncation by redrawing: the chance of 64 consecutive rejections at clip_sigmas >= 0.1 is
  // below 1e-100, so the loop bound is never the answer; it only keeps the loop finite.
  for (int i = 0; i < 64; ++i) {
    const double d = standard_normal(rng);
    if (std::abs(d) <= p.clip_sigmas) return d;
  }
  return 0.0;
}
}  // namespace

std::vector<std::string> parameter_names() {
  std::vector<std::string> out;
  for (const Entry& e : table()) out.emplace_back(e.name);
  return out;
}

void validate(const UncertaintySpec& spec, const model::VehicleParams& nominal) {
  std::set<std::string> seen;
  for (const Perturbation& p : spec.perturbations) {
    const Entry& e = find_entry(p.parameter);
    // Z_qdot and M_wdot are one parameter (see the header).
    const std::string key = (p.parameter == kMw) ? std::string(kZq) : p.parameter;
    if (!seen.insert(key).second)
      throw std::invalid_argument(
          "uncertainty: \"" + p.parameter + "\" is perturbed twice" +
          (key == kZq ? " (Z_qdot and M_wdot are kept equal, perturb one of them)" : ""));
    if (!(p.amount >= 0.0) || !std::isfinite(p.amount))
      throw std::invalid_argument("uncertainty: \"" + p.parameter + "\": amount must be finite and >= 0");
    if (p.distribution == PerturbationDistribution::Normal &&
        !(p.clip_sigmas >= 0.1 && p.clip_sigmas <= 10.0))
      throw std::invalid_argument("uncertainty: \"" + p.parameter + "\": clip_sigmas must be in [0.1, 10]");
    VehicleParams copy = nominal;
    if (p.mode == PerturbationMode::Relative && e.ref(copy) == 0.0)
      throw std::invalid_argument("uncertainty: \"" + p.parameter +
                                  "\" is 0 in the nominal vehicle, so a relative perturbation does nothing; "
                                  "use an absolute one");
  }
}

model::VehicleParams perturb(const model::VehicleParams& nominal, const UncertaintySpec& spec, Rng& rng,
                             std::vector<AppliedPerturbation>* applied) {
  validate(spec, nominal);
  VehicleParams out = nominal;
  for (const Perturbation& p : spec.perturbations) {
    const Entry& e = find_entry(p.parameter);
    double& value = e.ref(out);
    const double nominal_value = value;
    const double d = draw(p, rng);
    value = (p.mode == PerturbationMode::Relative) ? nominal_value * (1.0 + p.amount / 100.0 * d)
                                                   : nominal_value + p.amount * d;
    if (e.must_be_positive && !(value > 0.0))
      throw std::invalid_argument("uncertainty: \"" + p.parameter + "\" drawn as " + std::to_string(value) +
                                  " (must stay > 0); the perturbation is too wide");
    if (p.parameter == kZq) out.hydro.M_wdot = value;
    if (p.parameter == kMw) out.hydro.Z_qdot = value;
    if (applied) applied->push_back({p.parameter, nominal_value, value});
  }
  return out;
}

}  // namespace divesim::world

#include "gui/live_session.hpp"

#include <algorithm>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "control/registry.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/reference_profile.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace divesim::gui {
namespace {

control::ControllerRole role_of(const std::string& name) {
  for (const auto& d : control::registered_controllers())
    if (d.name == name) return d.role;
  throw std::invalid_argument("unknown controller '" + name + "'");
}

// An open-loop scenario gets the default controller holding its initial depth; the schedule keeps only
// its rudder, because in closed loop the controller owns the stern plane and the speed hold the thrust.
void close_the_loop(scenario::Scenario& s) {
  if (s.control) return;
  scenario::ControlConfig c;
  c.controller = kDefaultController;
  s.control = c;
  for (auto& e : s.schedule) e.stern.reset(), e.thrust.reset();
  std::erase_if(s.schedule, [](const scenario::ScheduleEntry& e) { return !e.rudder; });
}

// A controller needs a reference of its own kind; without one it holds the initial depth (pitch).
void give_reference_for(control::ControllerRole role, scenario::Scenario& s) {
  const auto& eta = s.initial.state.eta;
  if (role == control::ControllerRole::Pitch && s.reference.pitch.empty())
    s.reference.pitch.push_back(scenario::PitchPoint{0.0, eta[4]});
  if (role != control::ControllerRole::Pitch && s.reference.depth.empty())
    s.reference.depth.push_back(scenario::DepthPoint{0.0, eta[2], std::nullopt});
}

// Drops the profile's points from t on, so a new point at t stays the last one.
template <typename Point>
void cut_from(std::vector<Point>& points, double t) {
  std::erase_if(points, [t](const Point& p) { return p.t >= t; });
}

}  // namespace

LiveSession::LiveSession(scenario::Scenario scenario)
    : edited_(std::move(scenario)),
      original_environment_(edited_.environment),
      original_sensors_(edited_.sensors) {
  close_the_loop(edited_);
  give_reference_for(role_of(edited_.control->controller), edited_);
  rebuild();
}

void LiveSession::rebuild() {
  // Through the file text: the run is then the one `divesim run` makes of the saved file.
  const std::filesystem::path base =
      edited_.source.empty() ? std::filesystem::current_path() : edited_.source.parent_path();
  scenario::Scenario reloaded =
      scenario::parse_scenario(scenario::scenario_to_toml(edited_), edited_.name + " (as edited)", base);
  reloaded.source = edited_.source;
  auto source = std::make_unique<sim::ClosedLoopSource>(reloaded);
  source_ = source.get();
  role_ = role_of(reloaded.control->controller);
  simulation_ = std::make_unique<sim::Simulation>(reloaded, std::move(source));
  tuned_live_at_.reset();
  ++runs_;
}

sim::RunStatus LiveSession::step() {
  if (!running()) return simulation_->status();
  return simulation_->advance();
}

void LiveSession::reset() {
  rebuild();
}

double LiveSession::next_edit_time() const {
  return time() + 0.5 * edited_.control_period();
}

void LiveSession::note_live_edit() {
  if (!tuned_live_at_) tuned_live_at_ = time();
}

void LiveSession::set_parameter(const std::string& name, double value) {
  if (at_start()) {
    // Checked on a fresh controller first, so a refused value leaves the scenario as it was.
    auto probe = control::create_controller(edited_.control->controller, {},
                                            control::ControllerFiles{edited_.control->rule_base});
    probe->set(name, value);
    edited_.control->params[name] = value;
    rebuild();
    return;
  }
  source_->controller().set(name, value);
  edited_.control->params[name] = value;
  note_live_edit();
}

void LiveSession::choose_controller(const std::string& name) {
  const control::ControllerRole role = role_of(name);  // throws for an unknown name before anything changes
  edited_.control->controller = name;
  give_reference_for(role, edited_);
  edited_.control->params.clear();  // the new controller's defaults (and the vehicle's nominal model)
  rebuild();
}

double LiveSession::depth_reference() const {
  return sim::ReferenceProfile(edited_.reference, edited_.initial.state).at(next_edit_time()).z;
}
double LiveSession::pitch_reference() const {
  return sim::ReferenceProfile(edited_.reference, edited_.initial.state).at(next_edit_time()).theta;
}
double LiveSession::speed_reference() const {
  return sim::ReferenceProfile(edited_.reference, edited_.initial.state).at(next_edit_time()).u;
}

void LiveSession::set_depth_reference(double depth_m) {
  if (!(depth_m >= 0.0)) throw std::invalid_argument("reference.depth: expected a depth >= 0 m");
  if (at_start()) {
    edited_.reference.depth = {scenario::DepthPoint{0.0, depth_m, std::nullopt}};
    rebuild();
    return;
  }
  const double t = next_edit_time();
  cut_from(edited_.reference.depth, t);
  edited_.reference.depth.push_back(scenario::DepthPoint{t, depth_m, std::nullopt});
  source_->set_reference(edited_.reference, edited_.initial.state);
}

void LiveSession::set_pitch_reference(double pitch_rad) {
  if (at_start()) {
    edited_.reference.pitch = {scenario::PitchPoint{0.0, pitch_rad}};
    rebuild();
    return;
  }
  const double t = next_edit_time();
  cut_from(edited_.reference.pitch, t);
  edited_.reference.pitch.push_back(scenario::PitchPoint{t, pitch_rad});
  source_->set_reference(edited_.reference, edited_.initial.state);
}

void LiveSession::set_speed_reference(double speed_m_s) {
  if (!(speed_m_s > 0.0)) throw std::invalid_argument("reference.speed: expected a speed > 0 m/s");
  edited_.reference.speed = speed_m_s;
  if (at_start()) {
    rebuild();
    return;
  }
  source_->set_reference(edited_.reference, edited_.initial.state);
  note_live_edit();
}

void LiveSession::set_environment(bool on) {
  edited_.environment = original_environment_;
  if (!on) edited_.environment.params = {};  // still water; the update rate stays valid
  rebuild();
}

void LiveSession::set_sensors(bool on) {
  edited_.sensors = on ? original_sensors_ : scenario::SensorsConfig{};
  rebuild();
}

std::string LiveSession::scenario_toml() const {
  return scenario::scenario_to_toml(edited_);
}

void LiveSession::save_scenario(const std::filesystem::path& file) const {
  common::write_atomically(file, scenario_toml());
}

void LiveSession::save_telemetry(const std::filesystem::path& file) const {
  telemetry::write_telemetry_csv(simulation_->telemetry(), file);
}

}  // namespace divesim::gui

// divesim controllers [NAME]: the registered controllers with one line each; with a name, its
// parameters (unit, range, default, meaning) and the signals it records.
#include <iomanip>
#include <iostream>
#include <memory>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#include "common/number_format.hpp"
#include "control/registry.hpp"

namespace divesim::app {
namespace {

const char* role_text(control::ControllerRole role) {
  switch (role) {
    case control::ControllerRole::Pitch:
      return "pitch loop";
    case control::ControllerRole::Depth:
      return "depth";
    case control::ControllerRole::DepthOuter:
      return "depth, outer loop only";
  }
  return "";
}

void list(const std::string& name) {
  const auto all = control::registered_controllers();
  if (name.empty()) {
    std::size_t width = 0;
    for (const auto& d : all) width = std::max(width, d.name.size());
    for (const auto& d : all)
      std::cout << std::left << std::setw(static_cast<int>(width) + 2) << d.name << d.summary << " ["
                << role_text(d.role) << "]\n";
    return;
  }
  control::ControllerPtr c;
  try {
    c = control::create_controller(name);
  } catch (const std::invalid_argument& e) {
    std::cerr << "divesim controllers: " << e.what() << "\n";
    throw Exit(kExitBadInput);
  }
  std::cout << name << " parameters ([control.params] keys):\n";
  for (const auto& p : c->parameters())
    std::cout << "  " << p.name << " = " << common::format_number(c->get(p.name)) << " "
              << (p.unit == "-" ? "" : p.unit) << "  [" << common::format_number(p.min) << ", "
              << common::format_number(p.max) << "]  " << p.description << "\n";
  std::cout << name << " signals (telemetry columns):\n";
  for (const auto& s : c->signals())
    std::cout << "  " << s.name << " [" << s.unit << "]  " << s.description << "\n";
}

}  // namespace

void register_controllers(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  CLI::App* cmd =
      app.add_subcommand("controllers", "List the controllers; with a name, its parameters and signals");
  cmd->add_option("name", *name, "a controller to describe");
  cmd->callback([name] { list(*name); });
}

}  // namespace divesim::app

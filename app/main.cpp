// divesim: the command-line front end. Wiring only; each command lives in its own cmd_*.cpp.
#include <string>

#include "app/cli_support.hpp"
#include "app/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "DiveSim: adaptive depth control of the INFANTE AUV.\n"
      "Exit status: 0 ok, 1 failure while working, 2 bad input (nothing run), 3 simulation stopped early,\n"
      "130 interrupted by SIGINT/SIGTERM (outputs so far written, marked incomplete).",
      "divesim"};
  app.set_version_flag("--version", std::string("divesim ") + DIVESIM_VERSION);
  app.require_subcommand(1);
  divesim::app::register_run(app);
  divesim::app::register_scenarios(app);
  divesim::app::register_compare(app);
  divesim::app::register_controllers(app);
  divesim::app::register_sweep(app);
#ifdef DIVESIM_HAVE_RENDER
  divesim::app::register_render(app);
#endif
#ifdef DIVESIM_HAVE_GUI
  divesim::app::register_gui(app);
#endif
  return divesim::app::run_cli(app, argc, argv);
}

// divesim: the command-line front end. Wiring only; each command lives in its own cmd_*.cpp. The
// graphics commands (render, gui) are in the divesim-graphics module, loaded only when argv names one
// (app/graphics_module.hpp), so every other command starts without GL, X11 or LLVM.
#include <string>
#include <string_view>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#ifdef DIVESIM_HAVE_RENDER
#include "app/graphics_module.hpp"
#endif

namespace {

// The subcommand named on the command line: the first argument that is not an option (the top level
// has flags only, --help and --version, so no option value can come first). Empty when there is none.
[[maybe_unused]] std::string_view named_command(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return argv[i];
  }
  return {};
}

}  // namespace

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
  divesim::app::register_linearize(app);
#ifdef DIVESIM_HAVE_RENDER
  if (const int status = divesim::app::register_graphics_commands(app, named_command(argc, argv));
      status != 0) {
    return status;
  }
#endif
  return divesim::app::run_cli(app, argc, argv);
}

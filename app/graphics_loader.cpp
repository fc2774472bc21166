// Finding and loading the divesim-graphics module (app/graphics_module.hpp) with dlopen, and the
// render and gui entries of the command line that stand for it until a command needs it.
#include <dlfcn.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "app/cli_support.hpp"
#include "app/compare_video.hpp"
#include "app/graphics_module.hpp"
#include "sweep/run.hpp"

namespace divesim::app {
namespace {

// Where the module may be, in the order tried (see kGraphicsModuleFile).
std::vector<std::filesystem::path> module_candidates() {
  if (const char* dir = std::getenv("DIVESIM_MODULE_DIR"); dir != nullptr && *dir != '\0') {
    return {std::filesystem::path(dir) / kGraphicsModuleFile};
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const std::filesystem::path dir = exe.parent_path();
  return {dir / kGraphicsModuleFile, dir.parent_path() / kGraphicsModuleInstallDir / kGraphicsModuleFile};
}

// Loads the module at path; the reason in `error` when it cannot be used.
const GraphicsModule* open_module(const std::filesystem::path& path, std::string& error) {
  // RTLD_NOW: a symbol the executable lacks is reported here, not as a crash in the middle of a render.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = ::dlerror();
    error = "cannot load " + path.string() + ": " + (reason != nullptr ? reason : "unknown dlopen error");
    return nullptr;
  }
  using Entry = const GraphicsModule* (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(handle, kGraphicsModuleEntry));
  const GraphicsModule* module = entry != nullptr ? entry() : nullptr;
  if (module == nullptr) {
    error = path.string() + " is not a divesim graphics module (no " + kGraphicsModuleEntry + ")";
  } else if (module->abi != kGraphicsModuleAbi || std::string_view(module->version) != DIVESIM_VERSION ||
             module->cli_app_size != sizeof(CLI::App) ||
             module->run_record_size != sizeof(sweep::RunRecord) ||
             module->compare_video_size != sizeof(CompareVideo)) {
    error = path.string() + " is from another build of divesim (module " + module->version + ", interface " +
            std::to_string(module->abi) + "; this divesim " + DIVESIM_VERSION + ", interface " +
            std::to_string(kGraphicsModuleAbi) + "); rebuild or reinstall both together";
    module = nullptr;
  }
  // The module stays loaded for the life of the process (its callbacks are in the CLI app), so a
  // usable handle is never closed; an unusable one is.
  if (module == nullptr) ::dlclose(handle);
  return module;
}

}  // namespace

const GraphicsModule* load_graphics_module(std::string_view command) {
  static const GraphicsModule* loaded = nullptr;
  if (loaded != nullptr) return loaded;
  const std::vector<std::filesystem::path> candidates = module_candidates();
  for (const std::filesystem::path& path : candidates) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) continue;
    std::string error;
    loaded = open_module(path, error);
    if (loaded == nullptr) std::cerr << "divesim " << command << ": " << error << "\n";
    return loaded;
  }
  std::cerr << "divesim " << command << ": the graphics module " << kGraphicsModuleFile
            << " (rendering, the window and figures) was not found; looked for:";
  for (const std::filesystem::path& path : candidates) std::cerr << "\n  " << path.string();
  std::cerr << "\n(set DIVESIM_MODULE_DIR to the folder holding it)\n";
  return nullptr;
}

int register_graphics_commands(CLI::App& app, std::string_view command) {
#ifdef DIVESIM_HAVE_GUI
  constexpr bool with_gui = true;
#else
  constexpr bool with_gui = false;
#endif
  if (command == "render" || (with_gui && command == "gui")) {
    const GraphicsModule* module = load_graphics_module(command);
    if (module == nullptr) return kExitFailure;
    if (module->register_render == nullptr || (with_gui && module->register_gui == nullptr)) {
      std::cerr << "divesim " << command << ": the graphics module lacks `divesim " << command
                << "` (it was built with other options than this divesim)\n";
      return kExitFailure;
    }
    // Both, in the order of --help; only the named one runs.
    module->register_render(app);
    if (with_gui) module->register_gui(app);
    return kExitOk;
  }
  // Another command, or none: the entries of --help only. The module registers the real commands
  // whenever argv names them, so these are never chosen by the parser.
  const auto unreachable = [] { throw std::logic_error("a graphics command ran without its module"); };
  app.add_subcommand("render", kRenderDescription)->callback(unreachable);
  if (with_gui) app.add_subcommand("gui", kGuiDescription)->callback(unreachable);
  return kExitOk;
}

}  // namespace divesim::app

// The entry of the divesim-graphics module (app/graphics_module.hpp): the table of what it adds to
// divesim. Compiled into the module only; the executable reaches it through dlopen and dlsym.
#include "app/graphics_module.hpp"

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/compare_video.hpp"
#include "render/bode_figure.hpp"
#include "render/envelope_figures.hpp"
#include "render/gl_loader.hpp"
#include "render/osmesa_context.hpp"
#include "sweep/run.hpp"

namespace divesim::app {
namespace {

std::vector<std::filesystem::path> draw_envelope_figures(const std::filesystem::path& dir,
                                                         const sweep::SweepPlan& plan,
                                                         std::span<const sweep::RunRecord> records) {
  // The figures draw into framebuffer objects; the context's own buffer only has to exist.
  render::OsmesaContext context(16, 16);
  render::load_gl(context);
  std::vector<std::filesystem::path> files;
  for (const auto& figure : render::write_envelope_figures(plan, records, dir)) files.push_back(figure.file);
  return files;
}

void draw_bode_figure(const std::filesystem::path& file, const render::BodeFigure& figure) {
  render::OsmesaContext context(16, 16);
  render::load_gl(context);
  render::write_bode_figure(figure, file);
}

GraphicsModule make_module_table() {
  GraphicsModule table;
  table.abi = kGraphicsModuleAbi;
  table.version = DIVESIM_VERSION;
  table.cli_app_size = sizeof(CLI::App);
  table.run_record_size = sizeof(sweep::RunRecord);
  table.register_render = &register_render;
#ifdef DIVESIM_HAVE_GUI
  table.register_gui = &register_gui;
#endif
  table.write_envelope_figures = &draw_envelope_figures;
  table.check_compare_video = &check_compare_video;
  table.render_compare_video = &render_compare_video;
  table.compare_video_size = sizeof(CompareVideo);
  table.write_bode_figure = &draw_bode_figure;
  return table;
}

}  // namespace
}  // namespace divesim::app

extern "C" __attribute__((visibility("default"))) const divesim::app::GraphicsModule*
divesim_graphics_module() {
  static const divesim::app::GraphicsModule table = divesim::app::make_module_table();
  return &table;
}

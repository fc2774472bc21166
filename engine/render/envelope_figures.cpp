#include "render/envelope_figures.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "common/units.hpp"
#include "render/figure_grid.hpp"

namespace divesim::render {
namespace {

// Okabe-Ito, one per controller (cycled past seven).
const ImU32 kControllerColours[] = {IM_COL32(0, 114, 178, 255), IM_COL32(213, 94, 0, 255),
                                    IM_COL32(0, 158, 115, 255), IM_COL32(204, 121, 167, 255),
                                    IM_COL32(230, 159, 0, 255), IM_COL32(86, 180, 233, 255),
                                    IM_COL32(90, 90, 90, 255)};
const ImU32 kReference = IM_COL32(20, 20, 20, 255);

// The colour mixed with white: opaque tints, so the inner band reads on the outer one in print.
ImU32 tint(ImU32 colour, float amount) {
  const ImVec4 c = ImGui::ColorConvertU32ToFloat4(colour);
  auto mix = [&](float v) { return 1.0F - amount * (1.0F - v); };
  return ImGui::ColorConvertFloat4ToU32(ImVec4(mix(c.x), mix(c.y), mix(c.z), 1.0F));
}

struct Quantity {
  const char* file;
  const char* title;
  const char* axis;
  bool inverted;
  double scale;  // from the record's unit to the axis'
  std::function<const sweep::Band&(const sweep::Envelope&)> band;
  bool with_reference;
};

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(), [k](double x) { return x * k; });
  return out;
}

}  // namespace

sweep::Envelope controller_envelope(const sweep::SweepPlan& plan, std::span<const sweep::RunRecord> records,
                                    std::size_t controller, std::size_t manoeuvre) {
  // case_envelope takes the runs of one case: hand it this controller's runs of the manoeuvre under
  // every disturbance as if they were the runs of its first-disturbance case (same grid, reference).
  const std::size_t first_case = (controller * plan.manoeuvres.size() + manoeuvre) * plan.disturbances.size();
  std::vector<sweep::RunRecord> pooled;
  for (const sweep::RunRecord& r : records) {
    if (plan.controller_of(r.case_index) != controller || plan.manoeuvre_of(r.case_index) != manoeuvre)
      continue;
    pooled.push_back(r);
    pooled.back().case_index = first_case;
  }
  return sweep::case_envelope(plan, pooled, first_case);
}

std::vector<EnvelopeFigure> write_envelope_figures(const sweep::SweepPlan& plan,
                                                   std::span<const sweep::RunRecord> records,
                                                   const std::filesystem::path& dir) {
  const std::size_t controllers = plan.controllers.size();
  const std::size_t manoeuvres = plan.manoeuvres.size();
  std::vector<sweep::Envelope> envelopes;  // row-major, as the panels
  for (std::size_t m = 0; m < manoeuvres; ++m) {
    for (std::size_t c = 0; c < controllers; ++c)
      envelopes.push_back(controller_envelope(plan, records, c, m));
  }
  const Quantity quantities[] = {
      {"envelope_depth.png", "Depth envelopes", "depth z [m]", true, 1.0,
       [](const sweep::Envelope& e) -> const sweep::Band& { return e.depth; }, true},
      {"envelope_pitch.png", "Pitch envelopes", "pitch \xCE\xB8 [\xC2\xB0]", false, common::kDegPerRad,
       [](const sweep::Envelope& e) -> const sweep::Band& { return e.pitch; }, false},
  };
  std::vector<EnvelopeFigure> written;
  for (const Quantity& q : quantities) {
    FigureGrid figure;
    figure.title = q.title + std::string(" \xE2\x80\x94 sweep ") + plan.name;
    figure.caption = "per controller and manoeuvre, pooled over " + std::to_string(plan.disturbances.size()) +
                     " disturbances x " + std::to_string(plan.samples) +
                     " samples: min-max and 5-95 % bands, median" + (q.with_reference ? ", reference" : "") +
                     "; rows share their y axis";
    figure.columns = static_cast<int>(controllers);
    figure.width = std::max(1200, 520 * static_cast<int>(controllers));
    figure.height = std::max(560, 60 + 420 * static_cast<int>(manoeuvres));
    for (std::size_t m = 0; m < manoeuvres; ++m) {
      // One y range per row, over every band and the reference, so the panels of a row compare.
      double lo = 1e300, hi = -1e300;
      for (std::size_t c = 0; c < controllers; ++c) {
        const sweep::Envelope& e = envelopes[m * controllers + c];
        const sweep::Band& b = q.band(e);
        for (const auto* v : {&b.min, &b.max, q.with_reference ? &e.reference : &b.min}) {
          for (double x : *v) {
            if (std::isfinite(x)) {
              lo = std::min(lo, x * q.scale);
              hi = std::max(hi, x * q.scale);
            }
          }
        }
      }
      if (!(hi >= lo)) lo = hi = 0.0;  // no run reached any time: an empty, still labelled panel
      const double pad = 0.04 * std::max(hi - lo, 1e-3);
      for (std::size_t c = 0; c < controllers; ++c) {
        const sweep::Envelope& e = envelopes[m * controllers + c];
        const sweep::Band& b = q.band(e);
        const ImU32 colour = kControllerColours[c % std::size(kControllerColours)];
        ChartSpec spec;
        spec.title = plan.controllers[c] + " \xC2\xB7 " + plan.manoeuvres[m] + " (" + std::to_string(e.runs) +
                     " runs)";
        spec.x = {"time t [s]", e.t.empty() ? 0.0 : e.t.front(), e.t.empty() ? 1.0 : e.t.back(), false, 6};
        spec.y = {q.axis, lo - pad, hi + pad, q.inverted, 6};
        spec.bands.push_back(
            {e.t, scaled(b.min, q.scale), scaled(b.max, q.scale), tint(colour, 0.22F), "min-max"});
        spec.bands.push_back(
            {e.t, scaled(b.p05, q.scale), scaled(b.p95, q.scale), tint(colour, 0.5F), "5-95 %"});
        spec.series.push_back({e.t, scaled(b.p50, q.scale), colour, 2.0F, false, "median"});
        if (q.with_reference) spec.series.push_back({e.t, e.reference, kReference, 1.6F, true, "reference"});
        spec.legend = c == 0;  // the same key for every panel: once, in the first of each row
        figure.panels.push_back(std::move(spec));
      }
    }
    const auto file = dir / q.file;
    written.push_back({file, write_figure_grid(figure, file)});
  }
  return written;
}

}  // namespace divesim::render

// The fuzzy depth loop's rule activity over a run, as its rule table: which of the 7 x 7 rules did the
// work. engine/control/fuzzy_depth records each rule's firing strength as the signal
// fire_<depth_error term>_<depth_error_rate term> (prefixed "outer." in the fuzzy + MRAC cascade); the
// figure shades each cell of the table by the rule's mean firing over the run and prints it in percent.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/figure_page.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::render {

struct RuleActivity {
  std::string prefix;                                // "outer." in a cascade, "" for the fuzzy loop alone
  std::vector<std::string> error_terms, rate_terms;  // rows and columns, in the order the rules list them
  std::vector<double> mean;  // row-major, error_terms x rate_terms; NaN where the table has no such rule
  std::vector<std::size_t> signals;  // the telemetry's signal columns the table stands for
  double at(std::size_t error, std::size_t rate) const { return mean[error * rate_terms.size() + rate]; }
};

// The rule table of the first fire_*_* signals in the telemetry, with each rule's mean firing strength
// (over the samples where it is finite; the samples are evenly spaced in time). Empty when the run's
// controller has no such signals.
std::optional<RuleActivity> rule_activity(const telemetry::Telemetry& telemetry);

// Where the table's cells landed in the image (pixels, top-left origin), for tests.
struct RuleMapFrame {
  float left = 0, top = 0, cell_width = 0, cell_height = 0;
};

// Writes the figure on the page (atomically). Throws sim::OutputError when the file cannot be written.
RuleMapFrame write_rule_map(const RuleActivity& activity, const std::string& title,
                            const std::string& caption, const std::filesystem::path& file, FigurePage& page);

}  // namespace divesim::render

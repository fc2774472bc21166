// The text of the HUD's controller panel (render/hud.hpp): which gains and signals it lists, under
// which readable labels, and how each row's label and value are fitted into the panel's columns.
// Pure text: the width of a string comes from the caller (the HUD's font), so tests can check that
// every row fits.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "telemetry/telemetry.hpp"

namespace divesim::render {

// The panels' geometry at 720p (the HUD scales it with the frame height), as hud.cpp lays them out:
// the controller panel's width, the padding, where the value column starts (a fraction of the
// width), and the regular font's size.
inline constexpr float kControllerPanelWidth = 320.0F;
inline constexpr float kPanelPad = 10.0F;
inline constexpr float kValueColumn = 0.36F;
inline constexpr float kHudFontPx = 15.0F;
// The widths a controller-panel row has for its label and its value at 720p.
inline constexpr float kControllerLabelWidth = kValueColumn * kControllerPanelWidth - 0.5F * kPanelPad;
inline constexpr float kControllerValueWidth =
    (1.0F - kValueColumn) * kControllerPanelWidth - 2.0F * kPanelPad;

struct HudRow {
  std::string label, value, extra;
  bool fixed_value = false;  // the same all run (a gain): drawn with the fixed layer
};

// A parameter or signal name as people read it: Greek names as letters (vartheta1 -> ϑ1, theta_m ->
// θ_m), "_0" as "(0)", "_dot" as a prime, "_tilde" as "~", "hat_X" as "X^", a few long words
// shortened (centroid_resolution -> centr_res, feedforward -> ff). No cascade prefix: the
// rows of a cascade are grouped under "outer loop" / "inner loop" headings instead.
std::string readable_name(std::string_view name);

// The controller panel: the gains (parameters as run, at most 9 (a cascade: 4 of the outer loop and 5
// of the inner, in name order), flags left out, with their units),
// then the signals that explain the controller at this state (at most 7, its declared ones first,
// never a flag), each group of a cascade under its heading. The speed hold's gains are not listed.
std::vector<HudRow> controller_rows(const telemetry::Telemetry& t, const telemetry::Sample& now);

using TextWidth = std::function<float(const std::string&)>;

// text, shortened with an ellipsis (at a UTF-8 character boundary) to fit width.
std::string fit_text(const std::string& text, float width, const TextWidth& measure);

}  // namespace divesim::render

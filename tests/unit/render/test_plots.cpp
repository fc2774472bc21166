// Every run gets the figure set; each figure is a picture with the series drawn in their colours.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "control/registry.hpp"
#include "gl_test_context.hpp"
#include "image_analysis.hpp"
#include "render/plots.hpp"
#include "render/rule_map.hpp"
#include "sim/closed_loop_source.hpp"
#include "synthetic_telemetry.hpp"

namespace divesim::render {
namespace {

namespace fs = std::filesystem;

using testing::read_png;

// Pixels close to a colour (anti-aliasing blends the edges, so the line cores are what is counted).
std::size_t count_colour(const testing::Image& image, int r, int g, int b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    if (std::abs(image.rgb[i] - r) < 30 && std::abs(image.rgb[i + 1] - g) < 30 &&
        std::abs(image.rgb[i + 2] - b) < 30) {
      ++n;
    }
  }
  return n;
}

TEST(Plots, WritesTheThesisFigureSetWithTheSeriesDrawn) {
  testing::ensure_gl();
  const auto dir = testing::artifact_dir() / "plots";
  fs::remove_all(dir);
  const auto telemetry = testing::synthetic_dive(300.0, 10.0);
  const auto written = write_plots(telemetry, dir);
  std::set<std::string> names;
  for (const auto& path : written) names.insert(path.filename().string());
  for (const char* expected : {"depth.png", "pitch.png", "heave_rate.png", "stern_plane.png", "speed.png",
                               "trajectory_xz.png", "trajectory_xy.png", "signals.png"}) {
    EXPECT_TRUE(names.count(expected)) << expected;
  }
  EXPECT_FALSE(names.count("rudder.png")) << "no rudder figure when the rudder never moves";
  EXPECT_FALSE(names.count("rules.png")) << "no rule table without a fuzzy loop's firing signals";

  const auto depth = read_png(dir / "depth.png");
  ASSERT_EQ(depth.width, 1600);
  ASSERT_EQ(depth.height, 900);
  EXPECT_GT(count_colour(depth, 255, 255, 255), 1600U * 900U / 2U);  // white paper
  EXPECT_GT(count_colour(depth, 0, 114, 178), 1500U);                // the depth curve (blue)
  EXPECT_GT(count_colour(depth, 213, 94, 0), 800U);                  // the dashed reference (vermillion)
  EXPECT_GT(count_colour(depth, 20, 20, 20), 3000U);                 // axes, ticks, numbers, labels
  const auto signals = read_png(dir / "signals.png");
  EXPECT_GT(count_colour(signals, 0, 114, 178), 1000U);
  EXPECT_GT(count_colour(signals, 213, 94, 0), 1000U);
}

TEST(Plots, RudderFigureAppearsWhenTheRudderIsUsed) {
  testing::ensure_gl();
  const auto dir = testing::artifact_dir() / "plots_rudder";
  fs::remove_all(dir);
  auto telemetry = testing::still_vehicle(5.0, 0.0);
  for (auto& s : telemetry.samples) s.rudder = s.rudder_cmd = 0.4;
  const auto written = write_plots(telemetry, dir);
  EXPECT_TRUE(fs::exists(dir / "rudder.png"));
  EXPECT_FALSE(fs::exists(dir / "signals.png"));  // no controller signals recorded
}

// A fuzzy loop's telemetry: a depth error signal, the firings of a 3 x 3 rule table (Z, Z always fully; N,
// P at one half every other sample; the rest never) and a rule outside the two-input table.
const std::vector<std::string> kTerms = {"N", "Z", "P"};
telemetry::Telemetry fuzzy_loop_run(std::size_t& halves) {
  auto telemetry = testing::synthetic_dive(100.0, 10.0);
  telemetry.signal_names = {"outer.e_n[-]"};
  for (const auto& e : kTerms) {
    for (const auto& r : kTerms) telemetry.signal_names.push_back("outer.fire_" + e + "_" + r + "[-]");
  }
  telemetry.signal_names.push_back("inner.fire_rule3[-]");  // outside the two-input table
  halves = 0;
  for (std::size_t i = 0; i < telemetry.samples.size(); ++i) {
    auto& signals = telemetry.samples[i].signals;
    signals.assign(telemetry.signal_names.size(), 0.0);
    signals[0] = 0.3;
    signals[1 + 4] = 1.0;                     // Z, Z: always fully
    signals[1 + 2] = i % 2 == 0 ? 0.5 : 0.0;  // N, P: half the time at one half
    halves += i % 2 == 0;
    signals[10] = 1.0;
  }
  return telemetry;
}

// A fuzzy loop's firing signals (fire_<error term>_<rate term>) become its rule table, each cell shaded by
// the rule's mean firing over the run: the strongest rule in the figures' blue, a rule never fired white.
TEST(RuleMap, EachRuleCellIsShadedByItsMeanFiring) {
  testing::ensure_gl();
  const auto dir = testing::artifact_dir() / "rule_map";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::size_t halves = 0;
  auto telemetry = fuzzy_loop_run(halves);
  const std::vector<std::string>& terms = kTerms;
  const auto activity = rule_activity(telemetry);
  ASSERT_TRUE(activity.has_value());
  EXPECT_EQ(activity->prefix, "outer.");
  EXPECT_EQ(activity->signals, (std::vector<std::size_t>{1, 2, 3, 4, 5, 6, 7, 8, 9}));  // not e_n, not rule3
  EXPECT_EQ(activity->error_terms, terms);
  EXPECT_EQ(activity->rate_terms, terms);
  EXPECT_DOUBLE_EQ(activity->at(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(activity->at(0, 2),
                   0.5 * static_cast<double>(halves) / static_cast<double>(telemetry.samples.size()));
  EXPECT_EQ(activity->at(2, 0), 0.0);

  FigurePage page(1600, 900, 24.0F);  // the figure set's page (plots.cpp)
  const auto frame = write_rule_map(*activity, "Fuzzy rule activity", "test", dir / "rules.png", page);
  const auto image = read_png(dir / "rules.png");
  ASSERT_EQ(image.width, 1600);
  ASSERT_GT(frame.cell_width, 50.0F);
  // A point in each cell away from its number (which sits in the middle).
  const auto pixel = [&](std::size_t row, std::size_t column) {
    const int x = static_cast<int>(frame.left + (static_cast<float>(column) + 0.15F) * frame.cell_width);
    const int y = static_cast<int>(frame.top + (static_cast<float>(row) + 0.15F) * frame.cell_height);
    const std::uint8_t* p =
        &image.rgb[(static_cast<std::size_t>(y) * 1600U + static_cast<std::size_t>(x)) * 3U];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  const auto near = [](std::array<int, 3> a, std::array<int, 3> b) {
    return std::abs(a[0] - b[0]) <= 3 && std::abs(a[1] - b[1]) <= 3 && std::abs(a[2] - b[2]) <= 3;
  };
  EXPECT_TRUE(near(pixel(1, 1), {0, 114, 178})) << "the strongest rule";
  EXPECT_TRUE(near(pixel(2, 0), {255, 255, 255})) << "a rule that never fired";
  const double t = activity->at(0, 2);  // a quarter of the strongest: a quarter of the way to the blue
  EXPECT_TRUE(near(pixel(0, 2), {static_cast<int>(std::lround(255.0 * (1.0 - t))),
                                 static_cast<int>(std::lround(255.0 - t * (255.0 - 114.0))),
                                 static_cast<int>(std::lround(255.0 - t * (255.0 - 178.0)))}));

  telemetry.signal_names = {"outer.e_n[-]"};
  for (auto& s : telemetry.samples) s.signals.assign(1, 0.3);
  EXPECT_FALSE(rule_activity(telemetry).has_value());
}

// The figure set shows the rule firings as the rule table only: the other signals (here the depth error
// and a rule outside the table) fill the stacked signal figures, 4 a page, so one page instead of three.
TEST(Plots, RuleFiringsGoToTheRuleTableNotToTheSignalFigures) {
  testing::ensure_gl();
  const auto dir = testing::artifact_dir() / "plots_rule_firings";
  fs::remove_all(dir);
  std::size_t halves = 0;
  const auto telemetry = fuzzy_loop_run(halves);
  write_plots(telemetry, dir);
  EXPECT_TRUE(fs::exists(dir / "rules.png"));
  EXPECT_TRUE(fs::exists(dir / "signals.png"));
  EXPECT_FALSE(fs::exists(dir / "signals_2.png"));
}

}  // namespace
}  // namespace divesim::render

namespace divesim::render {
namespace {

// The run's controller-signal pages for a controller as the registry builds it: its declared
// explaining signals, one or two pages, never its flags.
std::vector<SignalPage> pages_of(const std::string& controller) {
  telemetry::Telemetry t;
  t.controller = controller;
  const auto c = control::create_controller(controller);
  for (const auto& s : c->signals()) t.signal_names.push_back(s.name + "[" + s.unit + "]");
  t.signal_names.push_back("speed_hold.error[m/s]");
  sim::describe_controller(*c, t);
  return controller_signal_pages(t, PlotOptions{}.signals_per_figure);
}

std::vector<std::string> names_on(const std::string& controller, const SignalPage& page) {
  const auto c = control::create_controller(controller);
  std::vector<std::string> names;
  const auto signals = c->signals();
  for (std::size_t k : page.signals) names.push_back(signals.at(k).name);
  return names;
}

TEST(SignalPages, EachControllerGetsOneOrTwoPagesOfTheSignalsThatExplainIt) {
  const std::map<std::string, std::vector<std::vector<std::string>>> expected = {
      {"pid", {{"e_z", "I_z", "theta_d", "e_theta"}, {"I_theta", "feedforward", "delta_s"}}},
      {"pitch_pid", {{"e_theta", "I_theta", "feedforward", "delta_s"}}},
      {"mrac_lyapunov", {{"e_theta", "k_x1", "k_x2", "k_r"}}},
      {"mrac_normalised", {{"e", "vartheta1", "vartheta2", "vartheta3"}}},
      {"fuzzy", {{"e_n", "edot_n", "y"}}},
      {"fuzzy_mrac",
       {{"outer.e_n", "outer.edot_n", "outer.y", "inner.e"},
        {"inner.vartheta1", "inner.vartheta2", "inner.vartheta3"}}},
      {"backstepping", {{"z_tilde", "theta_d", "theta_tilde", "V"}}},
      {"backstepping_adaptive",
       {{"z_tilde", "theta_d", "theta_tilde", "V"}, {"hat_M_uw", "hat_M_uq", "hat_minus_BG_B", "hat_M_0"}}},
  };
  for (const auto& [controller, pages] : expected) {
    const auto got = pages_of(controller);
    ASSERT_EQ(got.size(), pages.size()) << controller;
    for (std::size_t i = 0; i < pages.size(); ++i) {
      EXPECT_EQ(names_on(controller, got[i]), pages[i]) << controller << " page " << i + 1;
      EXPECT_EQ(got[i].file, i == 0 ? "signals.png" : "signals_2.png");
      EXPECT_EQ(got[i].title, "Controller signals (" + controller + ")" + (i == 0 ? "" : ", continued"));
    }
  }
  // Every registered controller: one or two pages, no flag on them.
  for (const auto& d : control::registered_controllers()) {
    const auto got = pages_of(d.name);
    EXPECT_GE(got.size(), 1u) << d.name;
    EXPECT_LE(got.size(), 2u) << d.name;
    for (const auto& page : got) {
      for (const auto& name : names_on(d.name, page)) {
        EXPECT_EQ(name.find("adapting"), std::string::npos) << d.name;
        EXPECT_EQ(name.find("saturated"), std::string::npos) << d.name;
      }
    }
  }
}

TEST(SignalPages, WithoutDeclarationsTheFirstSignalsButNotTheFlagsMakeAtMostTwoPages) {
  telemetry::Telemetry t;
  t.controller = "replayed";
  for (int i = 0; i < 12; ++i) t.signal_names.push_back("s" + std::to_string(i) + "[-]");
  t.flags = {"s1"};
  const auto pages = controller_signal_pages(t, 4);
  ASSERT_EQ(pages.size(), 2u);
  EXPECT_EQ(pages[0].signals, (std::vector<std::size_t>{0, 2, 3, 4}));
  EXPECT_EQ(pages[1].signals, (std::vector<std::size_t>{5, 6, 7, 8}));
}

}  // namespace
}  // namespace divesim::render

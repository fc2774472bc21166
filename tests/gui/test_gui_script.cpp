// The --script format: what parses, what is refused (with file:line), and when actions fall due.
#include <gtest/gtest.h>

#include "common/input_error.hpp"
#include "control/registry.hpp"
#include "gui/gui_script.hpp"
#include "gui/parameter_panel.hpp"
#include "gui/run_pace.hpp"

namespace divesim::gui {
namespace {

TEST(GuiScript, ParsesActionsWithTimesArgumentsAndComments) {
  const Script s = parse_script(
      "# tune and look\n"
      "at 0 speed max\n"
      "at 2.0 set inner.gamma 0.8   # faster adaptation\n"
      "\n"
      "at 5 set reference.depth 15\n"
      "at 8 screenshot shots/out.png\n"
      "at 10 quit\n",
      "t.script", "/tmp/base");
  ASSERT_EQ(s.actions.size(), 5U);
  EXPECT_EQ(s.actions[0].verb, Verb::speed);
  EXPECT_EQ(s.actions[1].verb, Verb::set);
  EXPECT_EQ(s.actions[1].t, 2.0);
  EXPECT_EQ(s.actions[1].args, (std::vector<std::string>{"inner.gamma", "0.8"}));
  EXPECT_EQ(s.actions[1].line, 3U);
  EXPECT_EQ(s.actions[3].verb, Verb::screenshot);
  EXPECT_EQ(s.resolve(s.actions[3].args[0]), std::filesystem::path("/tmp/base/shots/out.png"));
  EXPECT_EQ(s.resolve("/abs/x.png"), std::filesystem::path("/abs/x.png"));
}

TEST(GuiScript, RefusesBadLinesNamingEachOne) {
  try {
    parse_script(
        "at 1 set inner.gamma\n"  // missing value
        "at x quit\n"             // bad time
        "at 2 fly away\n"         // unknown verb
        "at 0.5 pause\n"          // goes back in time
        "at 3 speed warp\n"       // bad argument
        "at 4 set inner.gamma fast\n",
        "bad.script", ".");
    FAIL() << "expected InputError";
  } catch (const common::InputError& e) {
    const auto& m = e.messages();
    ASSERT_EQ(m.size(), 6U);
    EXPECT_NE(m[0].find("bad.script:1:"), std::string::npos) << m[0];
    EXPECT_NE(m[1].find("bad.script:2:"), std::string::npos) << m[1];
    EXPECT_NE(m[2].find("unknown action 'fly'"), std::string::npos) << m[2];
    EXPECT_NE(m[3].find("before the previous"), std::string::npos) << m[3];
    EXPECT_NE(m[4].find("warp"), std::string::npos) << m[4];
    EXPECT_NE(m[5].find("expected a number"), std::string::npos) << m[5];
  }
}

TEST(GuiScript, ActionsFallDueAtTheirSimTimeOrAtOnceWhenTheRunStands) {
  ScriptRunner r(parse_script("at 1 pause\nat 3 quit\n", "s", "."));
  EXPECT_EQ(r.due(0.98, true), nullptr);
  ASSERT_NE(r.due(1.0, true), nullptr);
  r.pop();
  EXPECT_EQ(r.due(2.0, true), nullptr);
  ASSERT_NE(r.due(2.0, false), nullptr) << "a paused or finished run must not stall the script";
  EXPECT_EQ(r.due(2.0, false)->verb, Verb::quit);
  r.pop();
  EXPECT_TRUE(r.finished());
  EXPECT_EQ(r.due(10.0, true), nullptr);
}

TEST(RunPace, ParsesSpeedsAndCapsAFrameStall) {
  EXPECT_EQ(RunPace::parse("realtime").factor, 1.0);
  EXPECT_TRUE(RunPace::parse("max").as_fast_as_possible);
  EXPECT_EQ(RunPace::parse("10").factor, 10.0);
  EXPECT_THROW(RunPace::parse("0"), std::invalid_argument);
  EXPECT_THROW(RunPace::parse("fast"), std::invalid_argument);
  EXPECT_THROW(RunPace::parse("4x"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(RunPace::parse("10").sim_seconds_for(0.02), 0.2);
  EXPECT_DOUBLE_EQ(RunPace::parse("realtime").sim_seconds_for(5.0), 0.1)
      << "a stall is not caught up at once";
  EXPECT_EQ(RunPace::parse("5").label(), "5x real time");
}

// Frames of wall_dt, each stepping 20 ms ticks as GuiApp::advance does; the sim time reached.
double run_paced(PaceClock& clock, double sim_time, int frames, double wall_dt, const RunPace& pace) {
  const double tick = 0.02;
  for (int f = 0; f < frames; ++f) {
    const double target = clock.target(sim_time, wall_dt, pace);
    while (PaceClock::tick_due(sim_time, tick, target)) sim_time += tick;
    clock.frame_ended(sim_time, false);
  }
  return sim_time;
}

TEST(PaceClock, RealTimeHoldsTheWallClockWhenFramesDoNotEndOnTicks) {
  // 40 frames/s against 50 Hz ticks: 1.25 ticks per frame. Stepping past each frame's share from
  // wherever the last tick ended made 2 ticks a frame, 1.6x real time.
  PaceClock clock;
  EXPECT_NEAR(run_paced(clock, 0.0, 400, 0.025, RunPace::parse("realtime")), 10.0, 0.01 + 1e-9);
  PaceClock fast;
  EXPECT_NEAR(run_paced(fast, 0.0, 300, 1.0 / 30.0, RunPace::parse("5")), 50.0, 0.01 + 1e-9);
}

TEST(PaceClock, DropsALagAndRestartsWhenTheRunMovedElsewhere) {
  const RunPace realtime = RunPace::parse("realtime");
  PaceClock clock;
  EXPECT_DOUBLE_EQ(clock.target(0.0, 0.05, realtime), 0.05);
  clock.frame_ended(0.02, true);  // out of budget after one tick: the rest is not owed
  EXPECT_DOUBLE_EQ(clock.target(0.02, 0.05, realtime), 0.07);
  clock.frame_ended(0.06, false);
  EXPECT_DOUBLE_EQ(clock.target(0.06, 0.05, realtime), 0.12) << "the 10 ms owed carries over";
  clock.frame_ended(0.12, false);
  EXPECT_DOUBLE_EQ(clock.target(0.0, 0.05, realtime), 0.05) << "a reset: the run is at 0 now";
  clock.frame_ended(0.04, false);
  clock.restart();
  EXPECT_DOUBLE_EQ(clock.target(0.04, 0.05, realtime), 0.09) << "a new pace starts from the run's time";
}

TEST(ParameterPanel, SliderSpansTheValidRangeOrAroundTheValue) {
  const SliderRange bounded = slider_range(0.0, 2.0, 0.5);
  EXPECT_EQ(bounded.lo, 0.0);
  EXPECT_EQ(bounded.hi, 2.0);
  EXPECT_FALSE(bounded.logarithmic);
  const SliderRange decades = slider_range(1e-4, 10.0, 0.5);
  EXPECT_TRUE(decades.logarithmic);
  const double inf = std::numeric_limits<double>::infinity();
  const SliderRange open = slider_range(0.0, inf, 3.0);
  EXPECT_EQ(open.lo, 0.0);
  EXPECT_EQ(open.hi, 33.0);
  const SliderRange both = slider_range(-inf, inf, -2.0);
  EXPECT_EQ(both.lo, -22.0);
  EXPECT_EQ(both.hi, 18.0);
}

TEST(ParameterPanel, SliderPositionsSnapToTheParameterKind) {
  EXPECT_EQ(snap_to_kind(control::ParamKind::Real, 2.6), 2.6);
  EXPECT_EQ(snap_to_kind(control::ParamKind::Integer, 2.6), 3.0);
  EXPECT_EQ(snap_to_kind(control::ParamKind::Integer, 2.4), 2.0);
  EXPECT_EQ(snap_to_kind(control::ParamKind::Flag, 0.7), 1.0);
  EXPECT_EQ(snap_to_kind(control::ParamKind::Flag, 0.2), 0.0);
}

// The kind a controller declares reaches the panel through Controller::parameters(), also through a
// cascade's prefixed names.
TEST(ParameterPanel, FlagsAndIntegersKeepTheirKindThroughTheCascade) {
  const auto controller = control::create_controller("fuzzy_mrac");
  bool saw_flag = false;
  for (const auto& p : controller->parameters()) {
    if (p.name == "inner.freeze_when_saturated") {
      saw_flag = true;
      EXPECT_EQ(p.kind, control::ParamKind::Flag);
    }
    if (p.name == "inner.gamma") {
      EXPECT_EQ(p.kind, control::ParamKind::Real);
    }
  }
  EXPECT_TRUE(saw_flag);
}

}  // namespace
}  // namespace divesim::gui

// The registry (every controller by name, unknown names with a suggestion), the cascade as a
// composition (prefixed parameters and signals, routing, range errors) and, for every registered
// controller, the by-name interface contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/cascade.hpp"
#include "control/registry.hpp"
#include "step_metrics.hpp"
#include "support/error_message.hpp"

namespace divesim::control {
namespace {

using test_support::message_of;

TEST(Registry, ListsEveryControllerSortedWithASummary) {
  const auto list = registered_controllers();
  std::vector<std::string> names;
  for (const auto& d : list) {
    names.push_back(d.name);
    EXPECT_FALSE(d.summary.empty()) << d.name;
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const char* required : {"mrac_mit", "mrac_normalised", "mrac_lyapunov", "fuzzy", "backstepping",
                               "backstepping_thesis", "backstepping_adaptive", "pid", "fuzzy_mrac",
                               "fuzzy_mrac_mit", "fuzzy_mrac_lyapunov", "fuzzy_pid", "pitch_pid"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
}

TEST(Registry, UnknownNameSuggestsTheClosest) {
  const std::string m = message_of([] { (void)create_controller("fuzy_mrac"); });
  EXPECT_NE(m.find("unknown controller 'fuzy_mrac'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'fuzzy_mrac'"), std::string::npos) << m;
  EXPECT_NE(message_of([] { (void)create_controller("backsteping"); }).find("'backstepping'"),
            std::string::npos);
}

TEST(Registry, AppliesParametersAndRejectsBadOnes) {
  auto c = create_controller("mrac_mit", {{"gamma", 123.0}, {"vartheta1_0", 3.0}});
  EXPECT_EQ(c->get("gamma"), 123.0);
  std::vector<double> v(c->signals().size());
  c->signal_values(v);
  EXPECT_EQ(v[testing::signal_index(*c, "vartheta1")], 3.0);  // initial value applied by reset()
  const std::string range = message_of([] { (void)create_controller("mrac_mit", {{"gamma", -1.0}}); });
  EXPECT_NE(range.find("'gamma'"), std::string::npos) << range;
  EXPECT_NE(range.find("outside"), std::string::npos) << range;
}

TEST(Cascade, ParametersAndSignalsAreTheChildrensPrefixed) {
  auto c = create_controller("fuzzy_mrac");
  EXPECT_EQ(c->name(), "fuzzy_mrac");
  const auto params = c->parameters();
  const auto has = [&](const std::string& n) {
    return std::any_of(params.begin(), params.end(), [&](const ParamInfo& p) { return p.name == n; });
  };
  EXPECT_TRUE(has("outer.error_scale"));
  EXPECT_TRUE(has("outer.pitch_scale_deg"));
  EXPECT_TRUE(has("inner.gamma"));
  EXPECT_TRUE(has("inner.alpha"));
  EXPECT_FALSE(has("gamma"));
  for (const auto& p : params)
    EXPECT_TRUE(p.name.starts_with("outer.") || p.name.starts_with("inner.")) << p.name;

  c->set("outer.error_scale", 5.0);
  c->set("inner.gamma", 0.7);
  EXPECT_EQ(c->get("outer.error_scale"), 5.0);
  EXPECT_EQ(c->get("inner.gamma"), 0.7);

  const std::string unprefixed = message_of([&] { c->set("gamma", 1.0); });
  EXPECT_EQ(unprefixed,
            "fuzzy_mrac: unknown parameter 'gamma' (cascade parameters start with 'outer.' or 'inner.'); did "
            "you mean "
            "'inner.gamma'?");
  EXPECT_NE(message_of([&] { c->set("gama", 1.0); }).find("; did you mean 'inner.gamma'?"),
            std::string::npos);
  EXPECT_NE(message_of([&] { c->set("inner.gama", 1.0); }).find("; did you mean 'inner.gamma'?"),
            std::string::npos);
  const std::string range = message_of([&] { c->set("inner.gamma", 1e6); });
  EXPECT_NE(range.find("inner loop"), std::string::npos) << range;
  EXPECT_NE(range.find("'gamma'"), std::string::npos) << range;

  const auto signals = c->signals();
  EXPECT_EQ(signals.front().name, "outer.e_n");
  EXPECT_TRUE(std::any_of(signals.begin(), signals.end(),
                          [](const SignalInfo& s) { return s.name == "inner.vartheta1"; }));
  std::vector<double> values(signals.size());
  c->signal_values(values);
  std::vector<double> wrong(signals.size() + 1);
  EXPECT_THROW(c->signal_values(wrong), std::invalid_argument);
}

TEST(Cascade, FeedsTheOuterPitchCommandToTheInnerLoop) {
  auto c = create_controller("fuzzy_mrac");
  Measurement m;
  m.u = 0.5;
  Reference ref;
  ref.z = 10.0;  // far below: the fuzzy loop asks for -Theta = -8 deg
  const Output out = c->update(m, ref, {}, 0.02);
  std::vector<double> v(c->signals().size());
  c->signal_values(v);
  EXPECT_NEAR(out.theta_cmd, -8.0 * testing::kDeg, 1e-4);
  EXPECT_NEAR(v[testing::signal_index(*c, "inner.theta_c")], out.theta_cmd, 1e-12);  // (clamped at 8 deg)
  EXPECT_GT(out.stern, 0.0);  // nose down needs delta_s > 0
  EXPECT_THROW(Cascade("x", nullptr, create_controller("pid")), std::invalid_argument);
}

TEST(Cascade, FuzzyMracDivesTenMetresInTheThesisTime) {
  // model.md [D-sim]: t90 = 323 s, within 5 % by 394 s, no overshoot (the thesis: < 500 s).
  auto c = create_controller("fuzzy_mrac");
  const auto s = testing::depth_step(testing::depth_run(*c, testing::infante("B"), 0.5, 10.0, 800.0), 10.0);
  EXPECT_GE(s.t90, 250.0);
  EXPECT_LE(s.t90, 400.0);
  EXPECT_LT(s.settle5, 500.0);
  EXPECT_LT(s.overshoot, 0.01);
  // With W - B = 22.4 N neither loop integrates: a steady offset of +0.1 ... +0.35 m remains.
  auto heavy = create_controller("fuzzy_mrac");
  const auto h =
      testing::depth_step(testing::depth_run(*heavy, testing::infante("B", 22.4), 0.5, 10.0, 1200.0), 10.0);
  EXPECT_GT(h.final_depth - 10.0, 0.1);
  EXPECT_LT(h.final_depth - 10.0, 0.35);
}

TEST(EveryController, HonoursTheByNameContract) {
  for (const auto& d : registered_controllers()) {
    auto c = create_controller(d.name);
    EXPECT_EQ(c->name(), d.name);
    for (const auto& p : c->parameters()) {
      const double value = c->get(p.name);
      EXPECT_GE(value, p.min) << d.name << "." << p.name;
      EXPECT_LE(value, p.max) << d.name << "." << p.name;
      EXPECT_NO_THROW(c->set(p.name, value)) << d.name << "." << p.name;
      EXPECT_THROW(c->set(p.name, p.max + std::max(1.0, std::abs(p.max))), std::invalid_argument)
          << d.name << "." << p.name;
      EXPECT_FALSE(p.unit.empty()) << d.name << "." << p.name;
      EXPECT_FALSE(p.description.empty()) << d.name << "." << p.name;
    }
    const auto signals = c->signals();
    std::vector<std::string> names;
    for (const auto& s : signals) names.push_back(s.name);
    std::sort(names.begin(), names.end());
    EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << d.name << ": duplicate signal";
    Measurement m;
    m.u = 0.5;
    Reference ref;
    ref.z = 1.0;
    ref.theta = 0.02;
    const Output out = c->update(m, ref, {}, 0.02);
    EXPECT_TRUE(std::isfinite(out.stern) && std::isfinite(out.theta_cmd)) << d.name;
    std::vector<double> v(signals.size());
    c->signal_values(v);
    for (std::size_t i = 0; i < v.size(); ++i)
      EXPECT_TRUE(std::isfinite(v[i])) << d.name << "." << signals[i].name;
    c->reset();
  }
}

}  // namespace
}  // namespace divesim::control

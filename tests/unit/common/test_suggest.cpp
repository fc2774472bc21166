// The one "did you mean" rule: which candidate, when none, and the wording every message uses.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/suggest.hpp"

namespace divesim::common {
namespace {

TEST(Suggest, EditDistanceCountsEditsAndTranspositionsIgnoringCase) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("duraton_s", "duration_s"), 1u);
  EXPECT_EQ(edit_distance("phyiscs", "physics"), 1u);  // one transposition
  EXPECT_EQ(edit_distance("defualt", "default"), 1u);
  EXPECT_EQ(edit_distance("STEP_S", "step_s"), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("gamma", "gamma"), 0u);
}

TEST(Suggest, ClosestMatchOnlyForPlausibleTypos) {
  const std::vector<std::string> keys = {"duration_s", "seed", "name", "description"};
  EXPECT_EQ(closest_match("duraton_s", keys), "duration_s");
  EXPECT_EQ(closest_match("sed", keys), "seed");
  EXPECT_EQ(closest_match("descripton", keys), "description");
  EXPECT_EQ(closest_match("NAME", keys), "name");  // case is no typo
  EXPECT_FALSE(closest_match("velocity", keys).has_value());
  EXPECT_FALSE(closest_match("x", keys).has_value());
  EXPECT_FALSE(closest_match("x", std::vector<std::string>{}).has_value());
  // A one-letter name gets no other letter: replacing everything is no typo.
  EXPECT_FALSE(closest_match("C", std::vector<std::string>{"A", "B"}).has_value());
}

TEST(Suggest, ControllerNamesAsTheRegistryListsThem) {
  const std::vector<std::string> names{"fuzzy_mrac", "fuzzy_pid", "pid", "backstepping"};
  EXPECT_EQ(closest_match("fuzy_mrac", names), "fuzzy_mrac");
  EXPECT_EQ(closest_match("backsteping", names), "backstepping");
  EXPECT_EQ(closest_match("pdi", names), "pid");
}

TEST(Suggest, TiesGoToTheFirstCandidate) {
  EXPECT_EQ(closest_match("cat", std::vector<std::string>{"cap", "car"}), "cap");
  EXPECT_EQ(closest_match("cat", std::vector<std::string>{"car", "cap"}), "car");
}

TEST(Suggest, DidYouMeanIsOneWordingOrNothing) {
  EXPECT_EQ(suggestion("inner.gamma"), "; did you mean 'inner.gamma'?");
  const std::vector<std::string> names{"default", "depth_profile", "neutral_hold"};
  EXPECT_EQ(did_you_mean("defualt", names), "; did you mean 'default'?");
  EXPECT_EQ(did_you_mean("neutral_hodl", names), "; did you mean 'neutral_hold'?");
  EXPECT_EQ(did_you_mean("zzzz", names), "");
  EXPECT_EQ(did_you_mean("default", std::vector<std::string>{}), "");
}

}  // namespace
}  // namespace divesim::common

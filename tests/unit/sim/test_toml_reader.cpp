// The checked TOML layer: every message has file:line:column, the dotted key, the expectation and
// what was found; unknown keys get a suggestion; errors are collected.
#include <gtest/gtest.h>

#include <array>
#include <string_view>

#include "common/input_error.hpp"
#include "scenario/toml_reader.hpp"

namespace divesim::sim {
namespace {

// Runs read() on the document and returns the single error message it must produce.
template <typename Read>
std::string only_error(const std::string& text, Read read) {
  scenario::TomlDocument doc = scenario::TomlDocument::parse_string(text, "x.toml");
  read(doc.root());
  try {
    doc.finish();
  } catch (const common::InputError& e) {
    EXPECT_EQ(e.messages().size(), 1u) << e.what();
    return e.messages().front();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

TEST(TomlReader, ReadsNumbersIntegersAsNumbersAndDefaults) {
  scenario::TomlDocument doc =
      scenario::TomlDocument::parse_string("a = 0.25\nb = 3\n[t]\nc = -1e-3\n", "x.toml");
  scenario::TableReader root = doc.root();
  EXPECT_EQ(root.number("a", scenario::Range::positive(), "s"), 0.25);
  EXPECT_EQ(root.number("b", scenario::Range::positive(), "s"), 3.0);
  EXPECT_EQ(root.number_or("missing", 7.5, scenario::Range::any(), ""), 7.5);
  EXPECT_FALSE(root.optional_number("missing2", scenario::Range::any(), "").has_value());
  EXPECT_EQ(root.section("t").number("c", scenario::Range::any(), "m"), -1e-3);
  EXPECT_FALSE(root.section("absent").present());
  EXPECT_NO_THROW(doc.finish());
}

TEST(TomlReader, OutOfRangeNamesFileLineColumnKeyExpectationAndValue) {
  const std::string message =
      only_error("name = \"n\"\n[physics]\nstep_s = -0.01\n", [](scenario::TableReader root) {
        root.string("name");
        root.section("physics").number("step_s", scenario::Range::open_closed(0, 0.1), "s");
      });
  EXPECT_EQ(message, "x.toml:3:1: key 'physics.step_s': expected a number in (0, 0.1] s, got -0.01");
}

TEST(TomlReader, WrongTypeSaysWhatWasFound) {
  const std::string message = only_error("[physics]\nstep_s = \"fast\"\n", [](scenario::TableReader root) {
    root.section("physics").number("step_s", scenario::Range::open_closed(0, 0.1), "s");
  });
  EXPECT_EQ(message, "x.toml:2:1: key 'physics.step_s': expected a number in (0, 0.1] s, got \"fast\"");
}

TEST(TomlReader, NonFiniteNumbersAreRefused) {
  const std::string message = only_error(
      "v = nan\n", [](scenario::TableReader root) { root.number("v", scenario::Range::any(), "m"); });
  EXPECT_EQ(message, "x.toml:1:1: key 'v': expected a finite number m, got nan");
}

TEST(TomlReader, MissingRequiredKeyPointsAtItsTable) {
  const std::string message = only_error("a = 1\n\n[physics]\nother = 2\n", [](scenario::TableReader root) {
    root.number("a", scenario::Range::any(), "");
    scenario::TableReader p = root.section("physics");
    p.number("other", scenario::Range::any(), "");
    p.number("step_s", scenario::Range::open_closed(0, 0.1), "s");
  });
  EXPECT_EQ(message,
            "x.toml:3:1: key 'physics.step_s': required key is missing; expected a number in (0, 0.1] s");
}

TEST(TomlReader, UnknownKeySuggestsTheClosestKnownKey) {
  const std::string message = only_error("duraton_s = 600\n", [](scenario::TableReader root) {
    root.number_or("duration_s", 1, scenario::Range::positive(), "s");
    root.number_or("seed", 1, scenario::Range::any(), "");
  });
  EXPECT_EQ(message, "x.toml:1:1: key 'duraton_s': unknown key; did you mean 'duration_s'?");
}

TEST(TomlReader, UnknownKeyWithoutNearMatchListsTheKnownKeys) {
  const std::string message = only_error("[physics]\nwibble = 1\n", [](scenario::TableReader root) {
    scenario::TableReader p = root.section("physics");
    p.number_or("step_s", 1, scenario::Range::any(), "");
    p.number_or("control_rate_hz", 1, scenario::Range::any(), "");
  });
  EXPECT_EQ(message,
            "x.toml:2:1: key 'physics.wibble': unknown key; expected one of: control_rate_hz step_s");
}

TEST(TomlReader, UnknownTableIsAnUnknownKeyOfItsParent) {
  const std::string message = only_error("[phyiscs]\nstep_s = 1\n", [](scenario::TableReader root) {
    root.section("physics");
    root.section("initial");
  });
  EXPECT_EQ(message,
            "x.toml:1:2: key 'phyiscs': unknown key; did you mean 'physics'?");  // the name, after '['
}

TEST(TomlReader, ChoiceListsAllowedValuesAndSuggests) {
  static constexpr std::array<std::string_view, 2> kinds = {"bullet", "rk4"};
  const std::string message = only_error("[physics]\nplant = \"bulet\"\n", [](scenario::TableReader root) {
    root.section("physics").choice_or("plant", kinds, "bullet");
  });
  EXPECT_EQ(message,
            "x.toml:2:1: key 'physics.plant': expected one of \"bullet\", \"rk4\", got \"bulet\"; did you "
            "mean 'bullet'?");
}

TEST(TomlReader, Vec3ChecksLengthAndEachElementAtItsOwnColumn) {
  const std::string length = only_error("p = [1, 2]\n", [](scenario::TableReader root) {
    root.vec3_or("p", model::Vec3::Zero(), scenario::Range::any(), "m");
  });
  EXPECT_EQ(length, "x.toml:1:1: key 'p': expected an array of 3 numbers m, got an array of 2 elements");
  const std::string element = only_error("p = [1, \"x\", 3]\n", [](scenario::TableReader root) {
    root.vec3_or("p", model::Vec3::Zero(), scenario::Range::non_negative(), "m");
  });
  EXPECT_EQ(element, "x.toml:1:9: key 'p[1]': expected a number >= 0 m, got \"x\"");
}

TEST(TomlReader, ArrayOfTablesEntriesHaveIndexedPaths) {
  const std::string message =
      only_error("[[schedule]]\nt_s = 0\n\n[[schedule]]\nt_s = -1\n", [](scenario::TableReader root) {
        for (scenario::TableReader e : root.array_of_tables("schedule"))
          e.number("t_s", scenario::Range::non_negative(), "s");
      });
  EXPECT_EQ(message, "x.toml:5:1: key 'schedule[1].t_s': expected a number >= 0 s, got -1");
}

TEST(TomlReader, IntegersMustBeIntegersInRange) {
  const std::string fractional = only_error("seed = 1.5\n", [](scenario::TableReader root) {
    root.integer_or("seed", 1, 0, std::numeric_limits<std::int64_t>::max());
  });
  EXPECT_EQ(fractional, "x.toml:1:1: key 'seed': expected an integer >= 0, got 1.5");
  const std::string negative =
      only_error("n = -2\n", [](scenario::TableReader root) { root.integer_or("n", 1, 0, 9); });
  EXPECT_EQ(negative, "x.toml:1:1: key 'n': expected an integer in [0, 9], got -2");
}

TEST(TomlReader, SyntaxErrorsKeepTomlPlusPlusLineAndColumn) {
  try {
    scenario::TomlDocument::parse_string("a = 1\nb = = 2\n", "x.toml");
    FAIL() << "no syntax error";
  } catch (const common::InputError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_EQ(e.messages()[0].rfind("x.toml:2:", 0), 0u) << e.messages()[0];
    EXPECT_NE(e.messages()[0].find("syntax error: "), std::string::npos) << e.messages()[0];
  }
}

TEST(TomlReader, MissingFileNamesIt) {
  try {
    scenario::TomlDocument::parse_file("/nonexistent/dir/x.toml");
    FAIL() << "no error";
  } catch (const common::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/x.toml: cannot open: No such file or directory");
  }
}

TEST(TomlReader, CollectsErrorsInFileOrderAndCountsTheOnesNotShown) {
  std::string text;
  for (int i = 0; i < 12; ++i) {
    text += 'k';
    text += std::to_string(i) + " = -1\n";
  }
  scenario::TomlDocument doc = scenario::TomlDocument::parse_string(text, "x.toml");
  scenario::TableReader root = doc.root();
  for (int i = 11; i >= 0; --i) {
    std::string key = "k";
    key += std::to_string(i);
    root.number(key, scenario::Range::positive(), "");
  }
  try {
    doc.finish();
    FAIL() << "no error";
  } catch (const common::InputError& e) {
    EXPECT_EQ(e.total(), 12u);
    ASSERT_EQ(e.messages().size(), common::Diagnostics::max_reported);
    EXPECT_EQ(e.messages()[0], "x.toml:1:1: key 'k0': expected a number > 0, got -1");
    EXPECT_EQ(e.messages()[7], "x.toml:8:1: key 'k7': expected a number > 0, got -1");
    EXPECT_NE(std::string(e.what()).find("(4 more errors not shown)"), std::string::npos) << e.what();
  }
}

TEST(TomlReader, RangeDescriptions) {
  EXPECT_EQ(scenario::Range::open_closed(0, 0.1).describe(), "in (0, 0.1]");
  EXPECT_EQ(scenario::Range::closed(-90, 90).describe(), "in [-90, 90]");
  EXPECT_EQ(scenario::Range::closed_open(1, 2).describe(), "in [1, 2)");
  EXPECT_EQ(scenario::Range::positive().describe(), "> 0");
  EXPECT_EQ(scenario::Range::non_negative().describe(), ">= 0");
  EXPECT_EQ(scenario::Range::non_positive().describe(), "<= 0");
  EXPECT_EQ(scenario::Range::any().describe(), "");
  EXPECT_TRUE(scenario::Range::open_closed(0, 0.1).contains(0.1));
  EXPECT_FALSE(scenario::Range::open_closed(0, 0.1).contains(0.0));
  EXPECT_FALSE(scenario::Range::any().contains(std::numeric_limits<double>::infinity()));
}

}  // namespace
}  // namespace divesim::sim

// Data files under the data root, and the files an input file names relative to itself.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "common/paths.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::common {
namespace {

TEST(Paths, DataPathFindsShippedFilesAndNamesWhereItLooked) {
  EXPECT_TRUE(std::filesystem::is_regular_file(data_path("assets/scenarios/default.toml")));
  try {
    (void)data_path("assets/no_such_file.toml");
    FAIL() << "found a file that does not exist";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("data file 'assets/no_such_file.toml' not found; looked in:\n  ", 0), 0u) << m;
  }
}

TEST(Paths, RelativeToTheNamingFilesFolderUnlessAbsolute) {
  EXPECT_EQ(path_relative_to("/a/b", "c.toml"), std::filesystem::path("/a/b/c.toml"));
  EXPECT_EQ(path_relative_to("/a/b", "../c.toml"), std::filesystem::path("/a/b/../c.toml"));
  EXPECT_EQ(path_relative_to("/a/b", "/x/c.toml"), std::filesystem::path("/x/c.toml"));
}

TEST(Paths, NamedFileBesideTheScenarioThenUnderAssets) {
  testing::TempDir dir;
  std::string tried;
  // Not beside it: the shipped one under assets/.
  EXPECT_EQ(find_named_file("vehicles/infante.toml", dir.path(), tried),
            std::filesystem::weakly_canonical(data_path("assets/vehicles/infante.toml")));
  EXPECT_EQ(tried, (dir / "vehicles/infante.toml").string());
  // Beside it wins.
  std::filesystem::create_directories(dir / "vehicles");
  testing::write_file(dir / "vehicles" / "infante.toml", "");
  tried.clear();
  EXPECT_EQ(find_named_file("vehicles/infante.toml", dir.path(), tried),
            std::filesystem::weakly_canonical(dir / "vehicles" / "infante.toml"));
  EXPECT_EQ(tried, "");
  // Absolute: only as written.
  EXPECT_EQ(find_named_file((dir / "vehicles" / "infante.toml").string(), "/elsewhere", tried),
            std::filesystem::weakly_canonical(dir / "vehicles" / "infante.toml"));
}

TEST(Paths, NamedFileNowhereListsEveryCandidate) {
  testing::TempDir dir;
  std::string tried;
  EXPECT_FALSE(find_named_file("nope.toml", dir.path(), tried).has_value());
  EXPECT_EQ(tried, (dir / "nope.toml").string() + ", assets/nope.toml");
  tried.clear();
  EXPECT_FALSE(find_named_file((dir / "nope.toml").string(), dir.path(), tried).has_value());
  EXPECT_EQ(tried, (dir / "nope.toml").string());
  // A folder is no file.
  tried.clear();
  EXPECT_FALSE(find_named_file(".", dir.path(), tried).has_value());
}

}  // namespace
}  // namespace divesim::common

// Whole files read as they are, and the message that names the file when that fails.
#include <gtest/gtest.h>

#include <string>

#include "common/input_error.hpp"
#include "common/text_file.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::common {
namespace {

std::string error_of(const std::filesystem::path& path) {
  try {
    (void)read_text_file(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.messages().size(), 1u);
    return e.what();
  }
  return "(no exception)";
}

TEST(TextFile, ReadsTheBytesAsTheyAre) {
  testing::TempDir dir;
  const std::string bytes = std::string("line 1\r\nline 2\n\0tail", 21) + "\xc3\xa9";
  testing::write_file(dir / "a.txt", bytes);
  EXPECT_EQ(read_text_file(dir / "a.txt"), bytes);
  testing::write_file(dir / "empty.txt", "");
  EXPECT_EQ(read_text_file(dir / "empty.txt"), "");
}

TEST(TextFile, AMissingFileOrAFolderIsAnInputErrorNamingIt) {
  testing::TempDir dir;
  EXPECT_EQ(error_of(dir / "none.toml"),
            (dir / "none.toml").string() + ": cannot open: No such file or directory");
  EXPECT_EQ(error_of(dir.path()), dir.path().string() + ": cannot open: Is a directory");
}

}  // namespace
}  // namespace divesim::common

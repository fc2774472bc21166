// Outputs appear complete or not at all.
#include <gtest/gtest.h>

#include "common/atomic_file.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

std::size_t entries(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, TargetAppearsOnlyOnCommitAndTheTemporaryGoes) {
  testing::TempDir dir;
  const auto target = dir / "telemetry.csv";
  testing::write_file(target, "old");
  {
    common::AtomicFile file(target);
    file.stream() << "new contents";
    EXPECT_EQ(testing::read_file(target), "old");  // readers see the old file until the rename
    EXPECT_TRUE(std::filesystem::exists(file.temp_path()));
    file.commit();
  }
  EXPECT_EQ(testing::read_file(target), "new contents");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, AbandonedWriteLeavesNothing) {
  testing::TempDir dir;
  {
    common::AtomicFile file(dir / "dive.mp4");
    file.stream() << "half a video";
  }
  EXPECT_EQ(entries(dir.path()), 0u);
}

TEST(AtomicFile, TemporaryKeepsTheExtensionForToolsThatGoByIt) {
  testing::TempDir dir;
  common::AtomicFile file(dir / "dive.mp4");
  EXPECT_EQ(file.temp_path().extension(), ".mp4");
  EXPECT_EQ(file.temp_path().parent_path(), dir.path());
  EXPECT_NE(file.temp_path().filename(), "dive.mp4");
  // An external writer that opens the temporary by name.
  testing::write_file(file.temp_path(), "frames");
  file.commit();
  EXPECT_EQ(testing::read_file(dir / "dive.mp4"), "frames");
}

TEST(AtomicFile, WriteAtomicallyAndFailuresNameThePath) {
  testing::TempDir dir;
  common::write_atomically(dir / "a.txt", "abc");
  EXPECT_EQ(testing::read_file(dir / "a.txt"), "abc");
  try {
    common::write_atomically(dir / "no" / "such" / "dir.txt", "x");
    FAIL() << "no error";
  } catch (const common::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such"), std::string::npos) << e.what();
  }
}

TEST(EnsureWritableDirectory, CreatesMissingDirectoriesAndRefusesImpossibleOnes) {
  testing::TempDir dir;
  common::ensure_writable_directory(dir / "a" / "b");
  EXPECT_TRUE(std::filesystem::is_directory(dir / "a" / "b"));
  EXPECT_EQ(entries(dir / "a" / "b"), 0u);  // the probe is gone
  testing::write_file(dir / "file", "x");
  // Under a regular file: impossible even for root, which ignores permission bits.
  EXPECT_THROW(common::ensure_writable_directory(dir / "file" / "out"), common::OutputError);
  EXPECT_THROW(common::ensure_writable_directory(dir / "file"), common::OutputError);
}

}  // namespace
}  // namespace divesim::sim

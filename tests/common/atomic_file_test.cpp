#include "common/atomic_file.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "support/temp_dir.h"

namespace {

TEST(AtomicFile, WritesWholeContentAndLeavesNoTemporary) {
  test_support::TempDir dir;
  const auto target = dir.path() / "program.mpf";
  common::write_file_atomically(target, "G1 X1\n");
  EXPECT_EQ(common::read_file(target), "G1 X1\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u);
}

TEST(AtomicFile, UncommittedWriterLeavesOldFileUntouched) {
  test_support::TempDir dir;
  const auto target = dir.write("report.json", "old");
  {
    common::AtomicFileWriter writer(target);
    writer.write("new but unfinished");
  }  // destroyed without commit: as if an exception unwound it
  EXPECT_EQ(common::read_file(target), "old");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u);
}

TEST(AtomicFile, LargeStreamedWriteIsComplete) {
  test_support::TempDir dir;
  const auto target = dir.path() / "big";
  common::AtomicFileWriter writer(target);
  const std::string line(99, 'x');
  for (int i = 0; i < 5000; ++i) writer.write(line + "\n");
  writer.commit();
  EXPECT_EQ(common::read_file(target).size(), 500000u);
}

TEST(AtomicFile, UnwritableFolderIsRuntimeError) {
  EXPECT_THROW(common::write_file_atomically("/nonexistent-dir/x", "a"), common::RuntimeError);
}

TEST(AtomicFile, ReadMissingFileNamesIt) {
  try {
    common::read_file("/nonexistent-file");
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent-file: no such file");
  }
}

}  // namespace

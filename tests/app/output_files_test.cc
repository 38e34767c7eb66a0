#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/output_dir.h"
#include "engine/record/atomic_file.h"
#include "engine/record/csv_writer.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("auvsim_" + name + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CsvWriter, NumbersRoundTripExactly) {
  const double values[] = {0.1, 1.0 / 3.0, -2.5e-300, 12345678.9, 0.0};
  std::string row;
  AppendCsvRow(&row, values, 5);
  std::stringstream in(row);
  for (double expected : values) {
    std::string cell;
    std::getline(in, cell, expected == 0.0 ? '\n' : ',');
    EXPECT_EQ(std::stod(cell), expected) << cell;
  }
}

TEST(CsvWriter, NonFiniteValuesAreWords) {
  std::string out;
  AppendNumber(&out, std::numeric_limits<double>::infinity());
  out.push_back(' ');
  AppendNumber(&out, -std::numeric_limits<double>::infinity());
  out.push_back(' ');
  AppendNumber(&out, std::nan(""));
  EXPECT_EQ(out, "inf -inf nan");
}

TEST(AtomicFile, InvisibleUntilCommittedAndRemovedWhenAbandoned) {
  const fs::path dir = FreshDir("atomic");
  {
    AtomicFile file(dir / "a.txt");
    file.Write("hello");
    file.Flush();
    EXPECT_FALSE(fs::exists(dir / "a.txt"));
  }
  EXPECT_FALSE(fs::exists(dir / "a.txt"));
  EXPECT_FALSE(fs::exists(dir / "a.txt.partial"));
  WriteFileAtomically(dir / "b.txt", "complete");
  EXPECT_EQ(ReadAll(dir / "b.txt"), "complete");
  fs::remove_all(dir);
}

TEST(OutputDirectory, ClearsStaleRunFilesAndKeepsOthers) {
  const fs::path dir = FreshDir("outdir");
  WriteFileAtomically(dir / "plan.csv", "old");
  WriteFileAtomically(dir / "notes.txt", "mine");
  WriteFileAtomically(dir / "report.html", "a page of the previous run");
  fs::create_directories(dir / "frames");
  PrepareOutputDirectory(dir);
  EXPECT_FALSE(fs::exists(dir / "plan.csv"));
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  fs::remove_all(dir);
}

TEST(OutputDirectory, UnwritableFolderIsAClearError) {
  if (geteuid() == 0) {
    // root ignores permission bits; a regular file in the way still cannot become a folder.
    const fs::path dir = FreshDir("blocked");
    WriteFileAtomically(dir / "file", "x");
    try {
      PrepareOutputDirectory(dir / "file" / "sub");
      FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot create output folder"));
    }
    fs::remove_all(dir);
    return;
  }
  const fs::path dir = FreshDir("readonly");
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(PrepareOutputDirectory(dir), std::runtime_error);
  fs::permissions(dir, fs::perms::owner_all);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvsim

// Replacing outputs as a whole: an object's folder while another process or thread replaces other
// parts of it (each holds the object's lock, so neither loses what the other wrote), and a set of
// files together.
#include "io/staged_folder.hpp"

#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "test_folder.hpp"

namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(StagedFolder, TwoStagersOfOneFolderTakeTurnsAndKeepEachOthersParts) {
  const fs::path dir = test_support::test_folder();
  const fs::path target = dir / "teapot";
  write_file(target / "old" / "kept.txt", "old");
  std::atomic<bool> first_staged{false};
  std::thread first([&] {
    io::StagedFolder stage(target, {"texture"});
    first_staged = true;
    // Long enough that the second stager, without the lock, would carry over the set without
    // texture/ and commit after this one.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    write_file(stage.path() / "texture" / "value.txt", "texture");
    stage.commit();
  });
  while (!first_staged) std::this_thread::yield();
  {
    io::StagedFolder stage(target, {"lightfield"});  // waits for the first
    write_file(stage.path() / "lightfield" / "slabs.txt", "slabs");
    stage.commit();
  }
  first.join();
  EXPECT_TRUE(fs::exists(target / "texture" / "value.txt"));
  EXPECT_TRUE(fs::exists(target / "lightfield" / "slabs.txt"));
  EXPECT_TRUE(fs::exists(target / "old" / "kept.txt"));
}

// Files replaced together: one never written fails the commit, and nothing is replaced.
TEST(AtomicFileSet, UnwrittenStagedFileFailsTheCommitAndReplacesNothing) {
  const fs::path folder = test_support::test_folder();
  io::write_file_atomically(folder / "a.txt", "old");
  {
    io::AtomicFileSet files;
    io::write_file_atomically(files.stage(folder / "a.txt"), "new");
    files.stage(folder / "b.txt");  // never written
    EXPECT_THROW(files.commit(), std::runtime_error);
  }
  std::ifstream in(folder / "a.txt");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "old");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"a.txt"});
}

}  // namespace

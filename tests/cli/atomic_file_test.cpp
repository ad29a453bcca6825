#include "bm/cli/atomic_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace bm::cli {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bm_atomic_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int files_in_dir() const {
    return static_cast<int>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

TEST_F(AtomicFileTest, SuccessLeavesOnlyTheTarget) {
  const std::string target = (dir_ / "out.txt").string();
  write_atomically(target, [](const std::string& temp) {
    EXPECT_NE(temp.find(".tmp."), std::string::npos);
    std::ofstream(temp) << "hello";
  });
  std::ifstream in(target);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "hello");
  EXPECT_EQ(files_in_dir(), 1);
}

TEST_F(AtomicFileTest, FailureLeavesNothingAndKeepsAnOldFile) {
  const std::string target = (dir_ / "out.txt").string();
  std::ofstream(target) << "old";
  EXPECT_THROW(write_atomically(target,
                                [](const std::string& temp) {
                                  std::ofstream(temp) << "half";
                                  throw std::runtime_error("disk full");
                                }),
               std::runtime_error);
  std::ifstream in(target);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");
  EXPECT_EQ(files_in_dir(), 1);
}

TEST_F(AtomicFileTest, UnwritableDirectoryIsAnErrorNamingTheFile) {
  const std::string target = (dir_ / "missing" / "out.txt").string();
  try {
    write_atomically(target, [](const std::string& temp) {
      std::ofstream(temp) << "x";  // fails silently: the directory does not exist
    });
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bm::cli

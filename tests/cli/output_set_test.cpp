#include "bm/cli/output_set.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/image_io.hpp"
#include "bm/cli/interrupt_cleanup.hpp"

namespace bm::cli {
namespace {

namespace fs = std::filesystem;

class OutputSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bm_output_set_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string read(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static void put(const std::string& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
  }
  int temporaries() const {
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) {
      if (e.path().filename().string().find(".tmp.") != std::string::npos) ++n;
    }
    return n;
  }
  // Runs body in a child process and returns its wait status.
  static int in_child(const std::function<void()>& body) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      body();
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
  }

  fs::path dir_;
};

TEST_F(OutputSetTest, NothingAppearsBeforeCommitAndEverythingAfter) {
  OutputSet set;
  write_text(set, path("a.txt"), "alpha");
  write_text(set, path("b.txt"), "beta");
  EXPECT_FALSE(fs::exists(path("a.txt")));
  EXPECT_FALSE(fs::exists(path("b.txt")));
  EXPECT_EQ(temporaries(), 2);
  EXPECT_EQ(set.paths(), (std::vector<std::string>{path("a.txt"), path("b.txt")}));
  set.commit();
  EXPECT_EQ(read(path("a.txt")), "alpha");
  EXPECT_EQ(read(path("b.txt")), "beta");
  EXPECT_EQ(temporaries(), 0);
  EXPECT_TRUE(set.empty());
}

TEST_F(OutputSetTest, DestructionWithoutCommitRemovesTemporariesAndKeepsOldFiles) {
  put(path("a.txt"), "old");
  {
    OutputSet set;
    write_text(set, path("a.txt"), "new");
    write_text(set, path("b.txt"), "beta");
  }
  EXPECT_EQ(read(path("a.txt")), "old");
  EXPECT_FALSE(fs::exists(path("b.txt")));
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputSetTest, AFailedWriteRemovesItsTemporaryAndTheSetStaysUsable) {
  OutputSet set;
  write_text(set, path("a.txt"), "alpha");
  EXPECT_THROW(set.write(path("b.txt"),
                         [](const std::string& temp) {
                           put(temp, "half");
                           throw std::runtime_error("disk full");
                         }),
               std::runtime_error);
  EXPECT_EQ(temporaries(), 1);
  set.commit();
  EXPECT_EQ(read(path("a.txt")), "alpha");
  EXPECT_FALSE(fs::exists(path("b.txt")));
}

TEST_F(OutputSetTest, ATargetThatIsADirectoryFailsBeforeAnyRename) {
  put(path("x-blinn.png"), "old");
  fs::create_directory(path("x-angular.png"));
  OutputSet set;
  write_text(set, path("x-blinn.png"), "new");
  write_text(set, path("x-angular.png"), "new");
  try {
    set.commit();
    FAIL() << "expected an error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("'" + path("x-angular.png") + "': cannot write: "),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read(path("x-blinn.png")), "old");
  EXPECT_TRUE(fs::is_directory(path("x-angular.png")));
  EXPECT_EQ(temporaries(), 0);
}

// A rename that fails after others succeeded (here: the second target's
// directory moved away under the run) gives the first target its old file
// back, and a target that did not exist is removed again.
TEST_F(OutputSetTest, AFailedRenameRestoresTheTargetsRenamedBeforeIt) {
  fs::create_directory(path("one"));
  fs::create_directory(path("two"));
  put(path("one/a.txt"), "old");
  OutputSet set;
  write_text(set, path("one/a.txt"), "new");
  write_text(set, path("one/c.txt"), "new");
  write_text(set, path("two/b.txt"), "new");
  fs::rename(path("two"), path("moved"));
  EXPECT_THROW(set.commit(), FileError);
  EXPECT_EQ(read(path("one/a.txt")), "old");
  EXPECT_FALSE(fs::exists(path("one/c.txt")));
  EXPECT_EQ(temporaries(), 1);  // two/b.txt's temporary, moved with its directory
  fs::remove_all(path("moved"));
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputSetTest, APathWrittenTwiceIsALogicError) {
  OutputSet set;
  write_text(set, path("a.txt"), "1");
  EXPECT_THROW(write_text(set, path("a.txt"), "2"), std::invalid_argument);
}

TEST_F(OutputSetTest, TheTemporarySuffixEndsTheTemporaryName) {
  OutputSet set;
  std::string seen;
  set.write(
      path("t.vcd"),
      [&](const std::string& temp) {
        seen = temp;
        put(temp, "vcd");
      },
      ".vcd");
  EXPECT_EQ(seen.substr(seen.size() - 4), ".vcd");
  EXPECT_NE(seen.find(".tmp."), std::string::npos);
  set.commit();
  EXPECT_EQ(read(path("t.vcd")), "vcd");
}

TEST_F(OutputSetTest, SigtermRemovesEveryTemporaryAndEndsTheProcessBySignal) {
  const std::string a = path("a.txt"), b = path("b.txt");
  put(a, "old");
  const int status = in_child([&] {
    OutputSet set;
    write_text(set, a, "new");
    set.write(b, [](const std::string& temp) {
      put(temp, "half");
      ::kill(::getpid(), SIGTERM);  // in the middle of a write
    });
    ::_exit(3);  // not reached
  });
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_EQ(temporaries(), 0);
  EXPECT_EQ(read(a), "old");
  EXPECT_FALSE(fs::exists(b));
}

TEST_F(OutputSetTest, SigintDuringAHoldWaitsForItsEnd) {
  const std::string a = path("a.txt"), marker = path("marker");
  const int status = in_child([&] {
    OutputSet set;
    write_text(set, a, "new");
    {
      InterruptCleanup::Hold hold;
      ::kill(::getpid(), SIGINT);
      put(marker, "still running");  // the signal waits for the hold
    }
    ::_exit(3);  // not reached: the hold's end acts on the signal
  });
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  EXPECT_EQ(read(marker), "still running");
  EXPECT_EQ(temporaries(), 0);
  EXPECT_FALSE(fs::exists(a));
}

TEST_F(OutputSetTest, ReleasedSlotsAreReused) {
  // More registrations than the table holds, a few at a time.
  for (int k = 0; k < InterruptCleanup::kMaxPaths + 10; ++k) {
    InterruptCleanup::release(InterruptCleanup::add(path("x")));
  }
  SUCCEED();
}

}  // namespace
}  // namespace bm::cli

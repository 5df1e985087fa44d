#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

#include <sys/stat.h>

#include "proxnav/common/atomic_file.hpp"
#include "proxnav/common/helper_thread.hpp"
#include "proxnav/common/load_error.hpp"
#include "proxnav/common/printable.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;

TEST(LoadError, FormatsFileLineColumnAndKeyPath) {
  const LoadError e("maps/house.yaml", 3, 14, "expected a number");
  EXPECT_STREQ(e.what(), "maps/house.yaml:3:14: expected a number");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 14);
  EXPECT_EQ(e.message(), "expected a number");
  EXPECT_STREQ(LoadError("a.pgm", 2, 0, "bad header").what(), "a.pgm:2: bad header");
  EXPECT_STREQ(LoadError("", 0, 0, "empty").what(), "<input>: empty");
  const LoadError k = LoadError::at_key("m.yaml", "robot.radius", "must be > 0");
  EXPECT_STREQ(k.what(), "m.yaml: robot.radius: must be > 0");
  EXPECT_EQ(k.key_path(), "robot.radius");
}

TEST(Printable, EscapesControlBytesAndBytesThatAreNotUtf8) {
  EXPECT_EQ(printable("plain ascii: 0.65"), "plain ascii: 0.65");
  EXPECT_EQ(printable("h\x01\x1b[31m.pgm"), "h\\x01\\x1b[31m.pgm");  // a terminal escape
  EXPECT_EQ(printable(std::string("a\0b\n\t\x7f", 6)), "a\\x00b\\x0a\\x09\\x7f");
  EXPECT_EQ(printable("\xff\xfe"), "\\xff\\xfe");
  // Well-formed UTF-8 is kept: 2, 3 and 4 bytes (é, σ, ≥, 😀).
  EXPECT_EQ(printable("caf\xc3\xa9 \xcf\x83 \xe2\x89\xa5 \xf0\x9f\x98\x80"),
            "caf\xc3\xa9 \xcf\x83 \xe2\x89\xa5 \xf0\x9f\x98\x80");
  // Truncated, overlong, surrogate and beyond U+10FFFF sequences are escaped byte by byte
  // (a following ASCII byte is kept).
  EXPECT_EQ(printable("\xc3"), "\\xc3");
  EXPECT_EQ(printable("\xe2\x89x"), "\\xe2\\x89x");
  EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf");
  EXPECT_EQ(printable("\xe0\x80\x80"), "\\xe0\\x80\\x80");
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");
  EXPECT_EQ(printable("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");
}

TEST(LoadError, QuotedBadInputIsPrintable) {
  const LoadError e("m.yaml", 4, 18, "'occupied_thresh': expected a number, found '\xff\xfe\x1b[2J'");
  EXPECT_STREQ(e.what(), "m.yaml:4:18: 'occupied_thresh': expected a number, found '\\xff\\xfe\\x1b[2J'");
}

TEST(AtomicFile, WritesThroughATempFileAndReplaces) {
  proxnav::testing::TempDir dir;
  const auto target = dir / "out.txt";
  write_file_atomic(target, "first");
  EXPECT_EQ(proxnav::testing::read_text(target), "first");
  write_file_atomic(target, "second");
  EXPECT_EQ(proxnav::testing::read_text(target), "second");
  EXPECT_FALSE(std::filesystem::exists(temp_path_for(target)));
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1);
}

TEST(AtomicFile, FailureLeavesTheOldFileIntact) {
  proxnav::testing::TempDir dir;
  const auto target = dir / "keep.txt";
  write_file_atomic(target, "old");
  EXPECT_THROW(write_file_atomic(dir / "missing_dir" / "x.txt", "new"), std::runtime_error);
  EXPECT_EQ(proxnav::testing::read_text(target), "old");
}

// The error names the file the user asked for (not the temporary one) and the reason; a target
// that is not a regular file is refused before anything is written, so nothing is left behind.
TEST(AtomicFile, ErrorsNameTheTargetAndTheReason) {
  proxnav::testing::TempDir dir;
  const auto missing = dir / "missing_dir" / "x.png";
  try {
    write_file_atomic(missing, "new");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot write: No such file or directory");
  }
  const auto busy = dir / "busy";  // a directory is never replaced
  std::filesystem::create_directories(busy / "inside");
  try {
    write_file_atomic(busy, "new");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), busy.string() + ": cannot write: it exists and is not a regular file");
  }
  EXPECT_TRUE(std::filesystem::is_directory(busy / "inside"));
  // Nor a FIFO (or a device: as root the rename replaced /dev/full with a regular file).
  const auto fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    write_file_atomic(fifo, "new");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), fifo.string() + ": cannot write: it exists and is not a regular file");
  }
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 2);  // busy/ and fifo, no temporary file
}

TEST(HelperThread, RunsEachTaskOnceAndWaitOrdersItsWrites) {
  common::HelperThread helper;
  helper.wait();  // nothing started: returns at once
  std::vector<int> seen;
  const auto caller = std::this_thread::get_id();
  std::thread::id ran_on;
  for (int i = 0; i < 50; ++i) {
    auto task = [&, i] {
      seen.push_back(i);  // plain writes, read by the owner after wait()
      ran_on = std::this_thread::get_id();
    };
    helper.start(task);
    helper.wait();
    ASSERT_EQ(seen.size(), static_cast<std::size_t>(i + 1));
    EXPECT_EQ(seen.back(), i);
  }
  EXPECT_NE(ran_on, caller);
}

// A helper that has not begun a task (here: held, as if it had no core) lets the owner withdraw
// it: the task never runs, and the helper takes the next one as usual.
TEST(HelperThread, AWithdrawnTaskNeverRuns) {
  common::HelperThread helper;
  helper.hold();
  int first = 0, second = 0;
  auto a = [&] { ++first; };
  helper.start(a);
  EXPECT_TRUE(helper.try_cancel());
  EXPECT_FALSE(helper.try_cancel());  // nothing left to withdraw
  helper.wait();                      // returns at once: nothing runs
  helper.release();
  auto b = [&] { ++second; };
  helper.start(b);
  helper.wait();
  EXPECT_EQ(first, 0);
  EXPECT_EQ(second, 1);
}

// Once the helper has begun a task, it cannot be withdrawn: it runs to its end, once.
TEST(HelperThread, ATaskThatHasBegunIsNotWithdrawn) {
  common::HelperThread helper;
  std::atomic<bool> began{false}, go{false};
  int runs = 0;
  auto task = [&] {
    began.store(true);
    while (!go.load()) std::this_thread::yield();
    ++runs;
  };
  helper.start(task);
  while (!began.load()) std::this_thread::yield();
  EXPECT_FALSE(helper.try_cancel());
  go.store(true);
  helper.wait();
  EXPECT_EQ(runs, 1);
  // Many start / withdraw races: each task runs exactly when it was not withdrawn.
  int ran = 0, withdrawn = 0;
  auto count = [&] { ++ran; };
  for (int i = 0; i < 2000; ++i) {
    helper.start(count);
    if (helper.try_cancel()) ++withdrawn;
    helper.wait();
  }
  EXPECT_EQ(ran + withdrawn, 2000);
}

TEST(HelperThread, WaitRethrowsTheTasksException) {
  common::HelperThread helper;
  auto bad = [] { throw std::runtime_error("flood failed"); };
  helper.start(bad);
  try {
    helper.wait();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "flood failed");
  }
  int n = 0;
  auto good = [&] { ++n; };
  helper.start(good);
  EXPECT_NO_THROW(helper.wait());  // the error was consumed; the helper still works
  EXPECT_EQ(n, 1);
}

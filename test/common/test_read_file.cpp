// read_file_limited: the one reader behind every loader; stops at its limit whatever the file is.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "proxnav/common/load_error.hpp"
#include "proxnav/common/read_file.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
namespace pt = proxnav::testing;

namespace {

std::string error_of(const std::filesystem::path& p, std::size_t limit, std::string_view what = "file") {
  try {
    read_file_limited(p, limit, what);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ReadFile, WholeFileUpToAndIncludingTheLimit) {
  pt::TempDir tmp;
  const std::string bytes("a\0b\r\n\xff", 6);  // binary-safe: NUL, CR, a high byte
  pt::write_text(tmp / "f", bytes);
  EXPECT_EQ(read_file_limited(tmp / "f", 6), bytes);
  EXPECT_EQ(error_of(tmp / "f", 5), (tmp / "f").string() + ": file larger than 5 bytes");
  pt::write_text(tmp / "empty", "");
  EXPECT_EQ(read_file_limited(tmp / "empty", 0), "");
  // Larger than one read chunk (64 KiB): every chunk is kept, in order.
  std::string big;
  for (int i = 0; i < 200000; ++i) big += static_cast<char>('a' + i % 26);
  pt::write_text(tmp / "big", big);
  EXPECT_EQ(read_file_limited(tmp / "big", big.size()), big);
  EXPECT_EQ(error_of(tmp / "big", big.size() - 1, "walls file"),
            (tmp / "big").string() + ": walls file larger than 199999 bytes");
}

TEST(ReadFile, MissingFileAndDirectoryAreNamed) {
  pt::TempDir tmp;
  // With the system's reason (it said only "cannot open map YAML file").
  EXPECT_EQ(error_of(tmp / "nope.yaml", 100, "map YAML file"),
            (tmp / "nope.yaml").string() + ": cannot open map YAML file: No such file or directory");
  EXPECT_EQ(error_of(tmp.path(), 100), tmp.path().string() + ": cannot open file: it is a directory");
}

// A device that never ends: the reader stops at the limit instead of filling the memory.
TEST(ReadFile, EndlessDeviceStopsAtTheLimit) {
  if (!std::filesystem::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  EXPECT_EQ(error_of("/dev/zero", kMaxTextFileBytes), "/dev/zero: file larger than 16 MiB");
  EXPECT_EQ(read_file_limited("/dev/null", 10), "");
}

TEST(ReadFile, LimitText) {
  EXPECT_EQ(byte_limit_text(kMaxTextFileBytes), "16 MiB");
  EXPECT_EQ(byte_limit_text(std::size_t{1} << 20), "1 MiB");
  EXPECT_EQ(byte_limit_text(std::size_t{1} << 30), "1 GiB");
  EXPECT_EQ(byte_limit_text(std::size_t{512} << 20), "512 MiB");
  EXPECT_EQ(byte_limit_text((std::size_t{1} << 20) + 1), "1048577 bytes");
  EXPECT_EQ(byte_limit_text(1000), "1000 bytes");
  EXPECT_EQ(byte_limit_text(0), "0 bytes");
}

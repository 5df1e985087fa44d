// Test helpers shared by every test binary: temp directories, running the proxnav executable,
// reading files, load errors' messages, and an ASCII printer for small grids (failing maps print
// readably).
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>

#include "proxnav/common/load_error.hpp"
#include "proxnav/costmap/costmap_2d.hpp"

namespace proxnav::testing {

/// Root of the source tree (scenarios/, domains/ live there).
inline std::filesystem::path source_dir() { return PROXNAV_SOURCE_DIR; }

/// A fresh temporary directory, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("proxnav_test_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// The message of the LoadError `f()` throws, or "no error".
template <class F>
std::string load_error_of(F&& f) {
  try {
    f();
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

/// The message of the std::invalid_argument `f()` throws, or "" when it throws none.
template <class F>
std::string invalid_argument_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

inline void write_text(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct CommandResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs a shell command line, capturing stdout and stderr separately.
inline CommandResult run_command(const std::string& cmdline) {
  TempDir tmp;
  const auto err_path = tmp / "stderr.txt";
  const std::string full = cmdline + " 2>" + err_path.string();
  CommandResult r;
  FILE* pipe = ::popen(full.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err_path);
  return r;
}

/// ASCII picture of a grid, top row = highest y: '.' free, '#' lethal, 'i' inscribed,
/// '?' unknown, digits 1-9 for graded costs (cost/28+1).
inline std::string ascii(const costmap::Costmap2D& m) {
  std::string s;
  for (int y = m.size_y() - 1; y >= 0; --y) {
    for (int x = 0; x < m.size_x(); ++x) {
      const int c = m.cost(x, y);
      char ch = '.';
      if (c == 255) ch = '?';
      else if (c == 254) ch = '#';
      else if (c == 253) ch = 'i';
      else if (c > 0) ch = static_cast<char>('1' + std::min(8, c / 28));
      s += ch;
    }
    s += '\n';
  }
  return s;
}

}  // namespace proxnav::testing

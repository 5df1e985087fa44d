// Atomic file writing: write to a temporary file beside the target, then rename over it.
// Every result proxnav writes to disk goes through this, so a crash never leaves half a file.
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unistd.h>

namespace proxnav {

/// Path of the temporary file used while writing `target` (same directory, so rename is atomic).
inline std::filesystem::path temp_path_for(const std::filesystem::path& target) {
  auto tmp = target;
  tmp += ".tmp." + std::to_string(static_cast<long>(::getpid()));
  return tmp;
}

/// Renames `tmp` over `target`; on failure removes `tmp` and throws std::runtime_error.
inline void commit_temp_file(const std::filesystem::path& tmp, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(target.string() + ": cannot write: " + ec.message());
  }
}

/// True when `target` exists and is not a regular file (a device, a directory, a FIFO): a rename
/// over it would replace it, so every writer refuses it.
inline bool exists_not_regular(const std::filesystem::path& target) {
  std::error_code ec;
  const auto st = std::filesystem::symlink_status(target, ec);
  return !ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st);
}

/// Writes `content` to `target` atomically. Throws std::runtime_error on I/O failure, naming the
/// target and the reason ("out/x.png: cannot write: No such file or directory").
/// A target that exists and is not a regular file (a device, a directory, a FIFO) is refused:
/// the rename would replace it.
inline void write_file_atomic(const std::filesystem::path& target, std::string_view content) {
  if (exists_not_regular(target))
    throw std::runtime_error(target.string() + ": cannot write: it exists and is not a regular file");
  const auto tmp = temp_path_for(target);
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error(target.string() + ": cannot write: " +
                               (errno != 0 ? std::strerror(errno) : "cannot create the file"));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      const int err = errno;
      out.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error(target.string() + ": cannot write: " +
                               (err != 0 ? std::strerror(err) : "write failed"));
    }
  }
  commit_temp_file(tmp, target);
}

}  // namespace proxnav

// Reading an input file whole, up to a size limit: the one way every loader reads its file. A
// directory, a pipe or a device such as /dev/zero gives a located error, not a hang or an OOM.
#pragma once

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "proxnav/common/load_error.hpp"

namespace proxnav {

/// The limit of text inputs that have none of their own (scenarios, walls, profiles, params,
/// render configs, PDDL): far above any real file, far below the machine's memory.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{16} << 20;

/// "16 MiB", "1 GiB", or "1000 bytes" when the limit is not a whole number of MiB.
inline std::string byte_limit_text(std::size_t bytes) {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  if (bytes >= (kMiB << 10) && bytes % (kMiB << 10) == 0) return std::to_string(bytes / (kMiB << 10)) + " GiB";
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

/// "" when `path` names something a loader can read (a file, a pipe, a device: read_file_limited
/// bounds them all), else why not: "not found" or "it is a directory".
inline std::string unreadable_reason(const std::filesystem::path& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) return "not found";
  if (std::filesystem::is_directory(st)) return "it is a directory";
  return "";
}

/// The bytes of `path`, at most `max_bytes`, read in chunks, so regular files, pipes and devices
/// all stop at the limit. `what` names the file in the messages. Throws LoadError(path):
/// "cannot open WHAT: REASON" (the system's, "No such file or directory", "Permission denied"),
/// "cannot open WHAT: it is a directory",
/// "WHAT larger than LIMIT" (byte_limit_text), "cannot read WHAT".
inline std::string read_file_limited(const std::filesystem::path& path, std::size_t max_bytes,
                                     std::string_view what = "file") {
  const std::string file = path.string();
  const std::string noun(what);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw LoadError(file, 0, 0, "cannot open " + noun + ": it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw LoadError(file, 0, 0, "cannot open " + noun + (err != 0 ? std::string(": ") + std::strerror(err) : std::string()));
  }
  std::string text;
  char chunk[1 << 16];
  while (in) {
    in.read(chunk, sizeof chunk);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got > max_bytes - text.size()) throw LoadError(file, 0, 0, noun + " larger than " + byte_limit_text(max_bytes));
    text.append(chunk, got);
  }
  if (in.bad()) throw LoadError(file, 0, 0, "cannot read " + noun);
  return text;
}

}  // namespace proxnav

// A command's output files written as one result: the file that vouches for the others (a run's
// metrics.json, an experiment's summary.json) is removed first and written last, and an earlier
// run's files this run does not write are removed, so a directory never mixes two runs.
#pragma once

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "proxnav/common/atomic_file.hpp"

namespace proxnav {

/// One output made in memory: its target and its bytes.
using OutputFile = std::pair<std::filesystem::path, std::string>;

/// Removes `path` when it is a regular file (an earlier run's output; a directory or a device in
/// its place is left alone, the writers refuse it). Throws std::runtime_error
/// ("D/metrics.json: cannot remove the earlier run's file: REASON") when it cannot.
inline void remove_earlier_output(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ec)) &&
      !std::filesystem::remove(path, ec) && ec)
    throw std::runtime_error(path.string() + ": cannot remove the earlier run's file: " + ec.message());
}

/// Writes `files` into `dir` in their order; the last one vouches for the others. Every target is
/// checked first: one that exists and is not a regular file throws before anything is removed
/// or written. Then the last file's earlier copy is removed, then every name of `owned` (the
/// command's whole set of output names) that `files` does not hold, and the files are written,
/// each atomically. So a write that fails half way leaves no voucher on disk, and the voucher
/// on disk means the other files beside it are its run's. Returns the paths written. Throws
/// std::runtime_error ("D/x: cannot write: REASON").
inline std::vector<std::filesystem::path> write_output_set(const std::vector<OutputFile>& files,
                                                           const std::filesystem::path& dir,
                                                           const std::vector<std::string>& owned) {
  for (const auto& [path, bytes] : files) {
    if (exists_not_regular(path))
      throw std::runtime_error(path.string() + ": cannot write: it exists and is not a regular file");
  }
  if (!files.empty()) remove_earlier_output(files.back().first);
  for (const auto& name : owned) {
    const std::filesystem::path path = dir / name;
    if (std::none_of(files.begin(), files.end(), [&](const OutputFile& f) { return f.first == path; }))
      remove_earlier_output(path);
  }
  std::vector<std::filesystem::path> written;
  for (const auto& [path, bytes] : files) {
    write_file_atomic(path, bytes);
    written.push_back(path);
  }
  return written;
}

}  // namespace proxnav

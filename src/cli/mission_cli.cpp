// Live status, Ctrl-C / SIGTERM cancellation and the summary of a mission run (see mission_cli.hpp).
#include "mission_cli.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <ostream>
#include <thread>

#include "command_registry.hpp"
#include "input_outputs.hpp"
#include "number_options.hpp"
#include "stop_signals.hpp"

namespace proxnav::cli {
namespace {

/// The part of a status line that identifies the action and its status: the time, percentages
/// and other numbers (distances left) are dropped, so they alone never print a new line.
std::string status_key(const std::string& line) {
  std::string s = line;
  if (s.rfind("t=", 0) == 0) {
    const auto sp = s.find(' ');
    s = sp == std::string::npos ? std::string() : s.substr(sp);
  }
  std::string key;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool in_number = std::isdigit(static_cast<unsigned char>(c)) ||
                           ((c == '.' || c == '%') && i > 0 && std::isdigit(static_cast<unsigned char>(s[i - 1])));
    // Digits glued to a name (r1, p1) are part of it; free-standing numbers are not.
    const bool glued = std::isdigit(static_cast<unsigned char>(c)) && i > 0 &&
                       (std::isalpha(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_');
    if (!in_number || glued) key.push_back(c);
  }
  return key;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

/// `s` padded to a column of width `w`; a longer value still gets one space, so columns never
/// run together (11551.0 s of τ beside 3182.14 m of d_t).
std::string pad(std::string s, std::size_t w) {
  s.append(s.size() < w ? w - s.size() : 1, ' ');
  return s;
}

}  // namespace

int default_run_threads() { return std::thread::hardware_concurrency() >= 2 ? 2 : 1; }

void add_threads_option(CLI::App& command, int& threads) {
  threads = default_run_threads();
  command
      .add_option("--threads", threads,
                  "Threads for this run: 2 lends it a helper thread (the social layer's drawing; "
                  "same results, faster), 1 runs on one")
      ->check(whole_number(1, 2))
      ->capture_default_str();
}

mission::MissionResult run_with_status(mission::MissionRunner& runner, bool quiet) {
  const StopSignals signals;
  bool cancelled = false;
  const bool tty = !quiet && ::isatty(STDERR_FILENO);
  std::string last_key;
  std::size_t ticks = 0;
  bool open_line = false;  // a CR-updated line is on screen
  auto on_tick = [&](const mission::MissionRunner& r) {
    if (!cancelled && stop_flag().load()) {
      cancelled = true;
      runner.cancel(stop_reason());  // the next step ends the mission, cancelled
    }
    if (quiet) return;
    ++ticks;
    const std::string line = r.status_line();
    const std::string key = status_key(line);
    if (key != last_key) {
      if (open_line) std::cerr << "\r\033[K";
      std::cerr << line << "\n";
      open_line = false;
      last_key = key;
    } else if (tty && ticks % 10 == 0) {
      std::cerr << "\r\033[K" << line << std::flush;
      open_line = true;
    }
  };
  mission::MissionResult result = runner.run(nullptr, on_tick);
  if (open_line) std::cerr << "\r\033[K" << std::flush;
  return result;
}

void print_mission_summary(std::ostream& out, const mission::MissionResult& result,
                           const mission::MissionSpec& spec, std::uint64_t seed,
                           const std::string& out_dir) {
  const auto& m = result.metrics;
  out << "mission " << spec.name << "  condition " << mission::to_string(spec.condition) << "  seed "
      << seed << "\n";
  out << "result: " << (result.success ? "SUCCESS" : result.cancelled ? "CANCELLED" : "FAILED");
  if (!result.reason.empty()) out << " (" << result.reason << ")";
  out << "\n";
  // Replans tried, not plans run less one: a replan that found no plan is in the reason chain
  // ("replan 1: no plan: ...") and was printed as "plans: 1 (0 replans)" beside it.
  const std::size_t executed = result.plans.size();
  const std::size_t tried = static_cast<std::size_t>(std::max(result.replans, 0));
  const std::size_t found = executed > 0 ? executed - 1 : 0;
  out << "plans: " << executed << " (" << tried << (tried == 1 ? " replan" : " replans");
  if (tried > found) out << ", " << (tried - found) << " of them found no plan";
  out << ")  simulated " << fmt("%.2f", result.sim_time_s) << " s in " << result.ticks << " ticks\n";
  out << "tau " << fmt("%.2f", m.tau_s) << " s   d_t " << fmt("%.2f", m.path_length_m) << " m   d_min "
      << (std::isfinite(m.d_min_m) ? fmt("%.3f", m.d_min_m) + " m (centre-centre, " + m.closest_person_id +
                                         " at " + fmt("%.1f", m.d_min_time_s) + " s), clearance " +
                                         fmt("%.3f", m.clearance_min_m) + " m"
                                   : std::string("n/a (no person seen)"))
      << "\n";
  const std::string rate = m.sample_rate_hz > 0 ? fmt("%.3g Hz", m.sample_rate_hz) : "every tick";
  // Shares of the Ψ samples; with none (a run that ended before its first tick) 0 of 0 is no share.
  auto shares = [&](double personal, double intimate) {
    if (m.psi_samples == 0) return std::string("n/a (no sample)");
    return "personal " + fmt("%.2f", personal) + " %  intimate " + fmt("%.2f", intimate) + " %";
  };
  out << "Psi ruler (cost on the proposed social map; personal 1..252, intimate >=253; " << rate << ", "
      << m.psi_samples << " samples): " << shares(m.psi_personal_percent, m.psi_intimate_percent) << "\n";
  out << "Psi geometric (distance; intimate < " << fmt("%.2f", m.intimate_radius_m) << " m, personal "
      << fmt("%.2f", m.intimate_radius_m) << ".." << fmt("%.2f", m.personal_radius_m) << " m; " << rate
      << "): " << shares(m.psi_personal_geometric_percent, m.psi_intimate_geometric_percent) << "\n";
  out << "collisions: " << m.collisions() << " (walls " << m.wall_collisions << ", people " << m.people_collisions
      << ")\n";
  if (!result.actions.empty()) {
    out << "\n" << pad("#", 3) << pad("action", 34) << pad("outcome", 11) << pad("start_s", 9) << pad("tau_s", 8)
        << pad("d_t_m", 7) << pad("d_min_m", 8) << pad("psi_p%", 7) << pad("psi_i%", 7) << "profile / reason\n";
    for (std::size_t i = 0; i < result.actions.size(); ++i) {
      const auto& a = result.actions[i];
      const metrics::SegmentMetrics* seg = nullptr;
      for (const auto& s : m.segments) {
        if (s.label == a.label && std::abs(s.start_time_s - a.start_s) < 0.5) {
          seg = &s;
          break;
        }
      }
      if (!seg) {
        for (const auto& s : m.segments)
          if (s.label == a.label) seg = &s;
      }
      out << pad(std::to_string(i + 1), 3) << pad(a.label, 34) << pad(a.outcome, 11)
          << pad(fmt("%.2f", a.start_s), 9) << pad(fmt("%.2f", a.end_s - a.start_s), 8);  // ticks are 0.05 s
      if (seg) {
        out << pad(fmt("%.2f", seg->path_length_m), 7)
            << pad(std::isfinite(seg->d_min_m) ? fmt("%.2f", seg->d_min_m) : "-", 8)
            << pad(seg->psi_samples > 0 ? fmt("%.1f", seg->psi_personal_percent) : "-", 7)
            << pad(seg->psi_samples > 0 ? fmt("%.1f", seg->psi_intimate_percent) : "-", 7);
      } else {
        out << pad("-", 7) << pad("-", 8) << pad("-", 7) << pad("-", 7);
      }
      out << (a.profile.empty() ? "" : a.profile);
      if (!a.reason.empty()) out << (a.profile.empty() ? "" : "; ") << a.reason;
      out << "\n";
    }
  }
  if (!out_dir.empty()) out << "\noutputs in " << out_dir << "\n";
}

bool prepare_output_dir(const std::filesystem::path& dir, const std::vector<std::string>& names,
                        const std::vector<std::pair<std::filesystem::path, std::string>>& inputs) {
  if (const auto clash = output_over_input(dir, names, inputs)) {
    std::cerr << "error: " << *clash << "; the run would replace it (give another --out)\n";
    return false;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec && !std::filesystem::is_directory(dir, ec)) ec = std::make_error_code(std::errc::not_a_directory);
  if (ec) {
    std::cerr << "error: " << dir.string() << ": cannot create the output directory: " << ec.message() << "\n";
    return false;
  }
  // A directory that exists but takes no files (read-only, /proc) fails here, not after the runs.
  const std::filesystem::path probe = dir / (".proxnav-probe." + std::to_string(static_cast<long>(::getpid())));
  errno = 0;
  const bool ok = static_cast<bool>(std::ofstream(probe, std::ios::binary | std::ios::trunc));
  const int err = errno;
  std::filesystem::remove(probe, ec);
  if (!ok) {
    std::cerr << "error: " << dir.string() << ": cannot write into the output directory: "
              << (err != 0 ? std::strerror(err) : "cannot create a file") << "\n";
    return false;
  }
  return true;
}

std::filesystem::path default_output_dir(const std::string& name) {
  std::string safe;
  for (const char c : name)
    safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.') ? c : '_';
  if (safe.empty() || safe.front() == '.') safe.insert(safe.begin(), '_');
  return std::filesystem::path("out") / safe;
}

int mission_exit_code(const mission::MissionResult& result) {
  if (result.cancelled) return stopped_exit_code();
  if (result.input_error) return kExitInputError;
  return result.success ? 0 : 1;
}

}  // namespace proxnav::cli

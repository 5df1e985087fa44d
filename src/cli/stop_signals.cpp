// SIGINT / SIGTERM handling of the run commands (see stop_signals.hpp).
#include "stop_signals.hpp"

#include <csignal>

namespace proxnav::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

extern "C" void on_stop_signal(int sig) {
  int none = 0;
  g_signal.compare_exchange_strong(none, sig);
  g_stop.store(true);
}

}  // namespace

StopSignals::StopSignals() {
  g_stop.store(false);
  g_signal.store(0);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
}

const std::atomic<bool>& stop_flag() { return g_stop; }

int stop_signal() { return g_signal.load(); }

std::string stop_reason() {
  return stop_signal() == SIGTERM ? "cancelled by SIGTERM" : "cancelled by the user (SIGINT)";
}

int stopped_exit_code() { return 128 + (stop_signal() == SIGTERM ? SIGTERM : SIGINT); }

}  // namespace proxnav::cli

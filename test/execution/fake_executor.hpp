// Fake action executors for the execution tests: succeed after N ticks, fail with a reason,
// never finish, fail to start; every call is recorded in a shared log.
#pragma once

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "proxnav/execution/action_executor.hpp"
#include "proxnav/execution/executor_registry.hpp"

namespace proxnav::execution::testing {

/// How one fake instance behaves.
struct Behaviour {
  enum Kind { SucceedAfter, FailAfter, Never, FailStart };
  Behaviour(Kind k = SucceedAfter, int n = 1, std::string why = {})
      : kind(k), ticks(n), reason(std::move(why)) {}

  Kind kind = SucceedAfter;
  int ticks = 1;                 ///< ticks until success / failure
  std::string reason;            ///< failure reason (FailAfter, FailStart)
  bool report_text = false;      ///< report "step k/N" as feedback text
  int progress_every = 1;        ///< progress changes only every this many ticks
};

/// Shared state of all fakes: the log of calls and the behaviours by step label.
struct FakeWorld {
  std::vector<std::string> log;  ///< "start move r1 home kitchen @0.00", "tick ...", "cancel ..."
  /// Behaviours by step label ("move r1 home kitchen"), used in order; the last one repeats.
  std::map<std::string, std::vector<Behaviour>> behaviours;
  std::map<std::string, int> used;
  /// Called from start() (e.g. to capture the knowledge base the action sees).
  std::function<void(const PlanStep&)> on_start;

  Behaviour next(const std::string& label) {
    auto it = behaviours.find(label);
    if (it == behaviours.end() || it->second.empty()) return {};
    int& k = used[label];
    const auto& v = it->second;
    return v[std::min<std::size_t>(static_cast<std::size_t>(k++), v.size() - 1)];
  }
};

inline std::string at(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "@%.2f", t);
  return buf;
}

class FakeExecutor : public ActionExecutor {
 public:
  explicit FakeExecutor(FakeWorld& world) : world_(world) {}

  StartResult start(const PlanStep& step, double now_s) override {
    label_ = step.label();
    b_ = world_.next(label_);
    world_.log.push_back("start " + label_ + " " + at(now_s));
    if (world_.on_start) world_.on_start(step);
    if (b_.kind == Behaviour::FailStart) return StartResult::failure(b_.reason);
    return StartResult::success();
  }

  ActionFeedback tick(double now_s) override {
    ++n_;
    world_.log.push_back("tick " + label_ + " " + at(now_s));
    const int shown = (n_ / b_.progress_every) * b_.progress_every;
    const std::string text =
        b_.report_text ? "step " + std::to_string(shown) + "/" + std::to_string(b_.ticks) : "";
    switch (b_.kind) {
      case Behaviour::SucceedAfter:
        if (n_ >= b_.ticks) return ActionFeedback::succeeded();
        return ActionFeedback::running(static_cast<double>(shown) / b_.ticks, text);
      case Behaviour::FailAfter:
        if (n_ >= b_.ticks) return ActionFeedback::failed(b_.reason);
        return ActionFeedback::running(static_cast<double>(shown) / b_.ticks, text);
      case Behaviour::Never:
      case Behaviour::FailStart:
        return ActionFeedback::running(0.0);
    }
    return {};
  }

  void cancel(double now_s) override { world_.log.push_back("cancel " + label_ + " " + at(now_s)); }

 private:
  FakeWorld& world_;
  Behaviour b_;
  std::string label_;
  int n_ = 0;
};

/// Registers a fake for `action` / `arity` that uses `world`.
inline void add_fake(ExecutorRegistry& reg, FakeWorld& world, const std::string& action,
                     std::size_t arity) {
  reg.add(action, arity, [&world] { return std::make_unique<FakeExecutor>(world); });
}

}  // namespace proxnav::execution::testing

// HelperThread: one background thread that runs one task at a time for its owner.
// A single run hands it work that cannot change its results (the social layer's drawing).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace proxnav::common {

/// The owner starts a task, goes on with its own work and waits for the task before it reads
/// what the task wrote: start() publishes, wait() acquires (the two threads' memory is ordered).
/// One task at a time; the task's callable must outlive wait(). An exception thrown by the task
/// is rethrown by wait().
///
/// The tasks of a simulation run are short (tens of microseconds to a millisecond) and come
/// every few hundred microseconds, while waking a sleeping thread costs about as much. So both
/// sides spin for a while (kSpin) before they block: the helper after a task, waiting for the
/// next; the owner in wait(). An idle helper sleeps.
///
/// The helper may not get a core at once (another process, a busy host). So the owner never
/// waits for a task that has not begun: try_cancel() withdraws it, and the owner does the work
/// itself. A task runs once or not at all, never both.
class HelperThread {
 public:
  HelperThread() : thread_([this] { loop(); }) {}
  ~HelperThread() {
    held_.store(false);
    stop_.store(true);
    seq_.fetch_add(1);
    {
      std::lock_guard lock(mutex_);
      wake_.notify_all();
    }
    thread_.join();
  }
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  /// Runs f() on the helper. A task started earlier must have been waited for.
  template <class F>
  void start(F& f) {
    fn_ = [](void* p) { (*static_cast<F*>(p))(); };
    ctx_ = &f;
    state_.store(kPosted, std::memory_order_release);  // publishes fn_ and ctx_
    seq_.fetch_add(1);
    if (sleeping_.load()) {
      std::lock_guard lock(mutex_);
      wake_.notify_one();
    }
  }

  /// Withdraws the started task if the helper has not begun it: true when it will not run (the
  /// owner does its work instead); false when it is running or done (wait() for it).
  bool try_cancel() {
    int posted = kPosted;
    return state_.compare_exchange_strong(posted, kIdle, std::memory_order_acq_rel);
  }

  /// Keeps the helper from beginning tasks until release(), as if it had no core: for tests of
  /// the owner's way around a helper that does not run (started tasks stay posted).
  void hold() { held_.store(true, std::memory_order_release); }
  void release() { held_.store(false, std::memory_order_release); }

  /// Blocks until the started task has finished (or was withdrawn); returns at once when none
  /// is running.
  void wait() {
    const auto t0 = std::chrono::steady_clock::now();
    for (unsigned i = 1; state_.load(std::memory_order_acquire) != kIdle; ++i) {
      if ((i & 63) == 0 && std::chrono::steady_clock::now() - t0 > kSpin) {
        std::unique_lock lock(mutex_);
        done_.wait(lock, [this] { return state_.load(std::memory_order_acquire) == kIdle; });
        break;
      }
      relax();
    }
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  static constexpr std::chrono::microseconds kSpin{2000};

  // Spin by yielding: a pause-instruction loop would, under a hypervisor, make the VM exit
  // (pause-loop exiting) and slow the owner's core as well.
  static void relax() { std::this_thread::yield(); }

  void loop() {
    std::uint64_t seen = 0;
    for (;;) {
      const auto t0 = std::chrono::steady_clock::now();
      for (unsigned i = 1; seq_.load(std::memory_order_acquire) == seen; ++i) {
        if ((i & 63) == 0 && std::chrono::steady_clock::now() - t0 > kSpin) {
          std::unique_lock lock(mutex_);
          sleeping_.store(true);
          wake_.wait(lock, [&] { return seq_.load() != seen; });
          sleeping_.store(false);
          break;
        }
        relax();
      }
      seen = seq_.load(std::memory_order_acquire);
      if (stop_.load()) return;
      while (held_.load(std::memory_order_acquire) && !stop_.load()) relax();  // hold()
      if (stop_.load()) return;
      // Claim the task; it may have been withdrawn, or a later one posted meanwhile (then this
      // claim takes that one, and the next round finds nothing to claim).
      int posted = kPosted;
      if (!state_.compare_exchange_strong(posted, kRunning, std::memory_order_acq_rel)) continue;
      try {
        fn_(ctx_);
      } catch (...) {
        error_ = std::current_exception();  // read by wait() after the state is seen idle
      }
      {
        std::lock_guard lock(mutex_);
        state_.store(kIdle, std::memory_order_release);
      }
      done_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  void (*fn_)(void*) = nullptr;
  void* ctx_ = nullptr;
  std::atomic<std::uint64_t> seq_{0};  // tasks started (and the stop request)
  // kPosted: started, not yet claimed (try_cancel() may withdraw it); kRunning: the helper
  // runs it; kIdle: none (finished, withdrawn, or never started).
  static constexpr int kIdle = 0, kPosted = 1, kRunning = 2;
  std::atomic<int> state_{kIdle};
  std::atomic<bool> sleeping_{false};  // the helper blocks on wake_
  std::atomic<bool> stop_{false};
  std::atomic<bool> held_{false};  // hold(): do not claim tasks
  std::exception_ptr error_;
  std::thread thread_;  // last: starts after the members it uses
};

}  // namespace proxnav::common

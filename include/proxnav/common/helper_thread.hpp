// HelperThread: one background thread that runs one task at a time for its owner.
// A single run hands it work that cannot change its results (a no-path check, a layer's drawing).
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
class HelperThread {
 public:
  HelperThread() : thread_([this] { loop(); }) {}
  ~HelperThread() {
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
    busy_.store(true, std::memory_order_relaxed);
    seq_.fetch_add(1);  // publishes fn_ and ctx_
    if (sleeping_.load()) {
      std::lock_guard lock(mutex_);
      wake_.notify_one();
    }
  }

  /// Blocks until the started task has finished; returns at once when none is running.
  void wait() {
    const auto t0 = std::chrono::steady_clock::now();
    for (unsigned i = 1; busy_.load(std::memory_order_acquire); ++i) {
      if ((i & 63) == 0 && std::chrono::steady_clock::now() - t0 > kSpin) {
        std::unique_lock lock(mutex_);
        done_.wait(lock, [this] { return !busy_.load(std::memory_order_acquire); });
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
      try {
        fn_(ctx_);
      } catch (...) {
        error_ = std::current_exception();  // read by wait() after busy_ is seen false
      }
      {
        std::lock_guard lock(mutex_);
        busy_.store(false, std::memory_order_release);
      }
      done_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  void (*fn_)(void*) = nullptr;
  void* ctx_ = nullptr;
  std::atomic<std::uint64_t> seq_{0};  // tasks started (and the stop request)
  std::atomic<bool> busy_{false};      // a task is started and not finished
  std::atomic<bool> sleeping_{false};  // the helper blocks on wake_
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;
  std::thread thread_;  // last: starts after the members it uses
};

}  // namespace proxnav::common

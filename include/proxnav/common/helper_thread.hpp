// HelperThread: one background thread that runs one task at a time for its owner.
// A single run hands it work that cannot change the run's results (a no-path check).
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace proxnav::common {

/// The owner starts a task, goes on with its own work and waits for the task before it reads
/// what the task wrote: start() and wait() order the two threads' memory (mutex hand-off).
/// One task at a time; the task's callable must outlive wait(). An exception thrown by the task
/// is rethrown by wait().
class HelperThread {
 public:
  HelperThread() : thread_([this] { loop(); }) {}
  ~HelperThread() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  /// Runs f() on the helper. A task started earlier must have been waited for.
  template <class F>
  void start(F& f) {
    std::lock_guard lock(mutex_);
    fn_ = [](void* p) { (*static_cast<F*>(p))(); };
    ctx_ = &f;
    busy_.store(true, std::memory_order_relaxed);
    wake_.notify_all();
  }

  /// Blocks until the started task has finished; returns at once when none is running. Spins
  /// briefly first: the tasks are short, and waking a sleeping thread costs tens of microseconds.
  void wait() {
    for (int i = 0; i < 20000 && busy_.load(std::memory_order_acquire); ++i) std::this_thread::yield();
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return !busy_.load(std::memory_order_relaxed); });
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  void loop() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return stop_ || fn_ != nullptr; });
      if (stop_) return;
      void (*fn)(void*) = std::exchange(fn_, nullptr);
      void* ctx = ctx_;
      lock.unlock();
      std::exception_ptr err;
      try {
        fn(ctx);
      } catch (...) {
        err = std::current_exception();
      }
      lock.lock();
      error_ = err;
      busy_.store(false, std::memory_order_release);
      done_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  void (*fn_)(void*) = nullptr;
  void* ctx_ = nullptr;
  std::atomic<bool> busy_{false};  // a task is started and not finished
  bool stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts after the members it uses
};

}  // namespace proxnav::common

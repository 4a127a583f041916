#pragma once
/// Two-way fork–join on one persistent worker thread.
///
/// The coupled model splits naturally in two: the left and the right rail (each with its pads,
/// its sleepers and its wheel contact) are independent within a right-hand side evaluation and
/// within the solve of I − γJ, and the integrator's vector operations split into halves. A time
/// step of the full model has ~100 such fork points of 2–40 µs each — too short for a thread
/// start (~20 µs) or a mutex/condition-variable handshake (~5–10 µs). The worker therefore spins
/// on an atomic counter for a while (~0.1 ms) before it sleeps (C++20 atomic wait), so forks that
/// follow each other closely cost ~0.1–0.3 µs. If the worker has not picked up a task by the
/// time the caller has finished its own part (e.g. it is descheduled on a busy machine), the
/// caller runs the task itself: a loaded machine degrades to serial speed, not below it.
///
/// With one thread both parts run on the caller, first `on_caller` then `on_worker`. The work is
/// split the same way whatever the thread count, and the two parts must write disjoint memory,
/// so results are bitwise the same with one or two threads.
#include <atomic>
#include <cstdint>
#include <exception>
#include <thread>
#include <type_traits>
#include <utility>

namespace wtsim::core {

class ForkJoin {
 public:
  /// threads: 1 (no worker) or 2. Throws std::invalid_argument otherwise.
  explicit ForkJoin(int threads);
  ~ForkJoin();
  ForkJoin(const ForkJoin&) = delete;
  ForkJoin& operator=(const ForkJoin&) = delete;

  [[nodiscard]] int threads() const { return worker_.joinable() ? 2 : 1; }

  /// Runs on_caller() on this thread and on_worker() on the worker, returns when both are done.
  /// An exception from either part is rethrown here (the caller's first) after both finished.
  template <class OnCaller, class OnWorker>
  void run(OnCaller&& on_caller, OnWorker&& on_worker) {
    if (!worker_.joinable()) {
      std::exception_ptr caller_error;
      try {
        on_caller();
      } catch (...) {
        caller_error = std::current_exception();
      }
      if (!caller_error) {
        on_worker();
        return;
      }
      try {
        on_worker();  // both parts always run, as with a worker
      } catch (...) {
      }
      std::rethrow_exception(caller_error);
    }
    using W = std::remove_reference_t<OnWorker>;
    post([](void* f) { (*static_cast<W*>(f))(); }, const_cast<void*>(static_cast<const void*>(&on_worker)));
    std::exception_ptr caller_error;
    try {
      on_caller();
    } catch (...) {
      caller_error = std::current_exception();
    }
    std::exception_ptr worker_error = join();
    if (caller_error) std::rethrow_exception(caller_error);
    if (worker_error) std::rethrow_exception(worker_error);
  }

  /// The number of hardware threads this process may run on (sched affinity), at least 1.
  [[nodiscard]] static int available_threads();

 private:
  void post(void (*task)(void*), void* argument);
  std::exception_ptr join();
  void worker_loop();

  std::thread worker_;
  void (*task_)(void*) = nullptr;
  void* argument_ = nullptr;
  std::exception_ptr worker_error_;
  // 32-bit counters: C++20 atomic wait maps to a futex on them (wrap-around is harmless: equality only)
  std::atomic<std::uint32_t> posted_{0};    // incremented by the caller for each task (0: none yet)
  std::atomic<std::uint32_t> claimed_{0};   // number of the last task taken (by the worker or the caller)
  std::atomic<std::uint32_t> finished_{0};  // set by the worker to the number of the task it finished
  std::atomic<bool> stop_{false};
};

/// a() and b() on `fork_join`, or one after the other when it is nullptr (a serial caller).
template <class A, class B>
void run_pair(ForkJoin* fork_join, A&& a, B&& b) {
  if (fork_join != nullptr)
    fork_join->run(std::forward<A>(a), std::forward<B>(b));
  else
    a(), b();
}

}  // namespace wtsim::core

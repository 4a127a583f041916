#include "model/core/fork_join.hpp"

#include <sched.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace wtsim::core {
namespace {

// ~0.1 ms of polling before a thread sleeps: longer than the gaps between the forks of one
// time step, far shorter than a step of the scheduler.
constexpr int spin_iterations = 4000;

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Waits until `counter` differs from `old` (spin, then block), returns the new value.
std::uint32_t wait_for_change(const std::atomic<std::uint32_t>& counter, std::uint32_t old) {
  for (int i = 0; i < spin_iterations; ++i) {
    const std::uint32_t v = counter.load(std::memory_order_acquire);
    if (v != old) return v;
    cpu_relax();
  }
  for (;;) {
    counter.wait(old, std::memory_order_acquire);
    const std::uint32_t v = counter.load(std::memory_order_acquire);
    if (v != old) return v;
  }
}

}  // namespace

ForkJoin::ForkJoin(int threads) {
  if (threads != 1 && threads != 2)
    throw std::invalid_argument("fork-join: " + std::to_string(threads) + " threads, expected 1 or 2");
  if (threads == 2) worker_ = std::thread([this] { worker_loop(); });
}

ForkJoin::~ForkJoin() {
  if (!worker_.joinable()) return;
  stop_.store(true, std::memory_order_release);
  posted_.fetch_add(1, std::memory_order_acq_rel);
  posted_.notify_one();
  worker_.join();
}

void ForkJoin::post(void (*task)(void*), void* argument) {
  task_ = task;
  argument_ = argument;
  posted_.fetch_add(1, std::memory_order_acq_rel);  // publishes task_ and argument_
  posted_.notify_one();
}

std::exception_ptr ForkJoin::join() {
  const std::uint32_t task = posted_.load(std::memory_order_relaxed);
  std::uint32_t expected = task - 1;
  if (claimed_.compare_exchange_strong(expected, task, std::memory_order_acq_rel)) {
    // the worker has not started it: run it here rather than wait for the worker to be scheduled
    try {
      task_(argument_);
    } catch (...) {
      return std::current_exception();
    }
    return nullptr;
  }
  std::uint32_t done = finished_.load(std::memory_order_acquire);
  while (done != task) done = wait_for_change(finished_, done);
  std::exception_ptr e = worker_error_;
  worker_error_ = nullptr;
  return e;
}

void ForkJoin::worker_loop() {
  std::uint32_t seen = 0;
  for (;;) {
    seen = wait_for_change(posted_, seen);
    if (stop_.load(std::memory_order_acquire)) return;
    std::uint32_t expected = seen - 1;
    if (!claimed_.compare_exchange_strong(expected, seen, std::memory_order_acq_rel)) continue;  // the caller ran it
    try {
      task_(argument_);
    } catch (...) {
      worker_error_ = std::current_exception();
    }
    finished_.store(seen, std::memory_order_release);
    finished_.notify_one();
  }
}

int ForkJoin::available_threads() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace wtsim::core

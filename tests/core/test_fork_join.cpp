// The two-way fork–join (model/core/fork_join.hpp): both parts run exactly once per fork,
// errors come back to the caller, and the worker thread is really used.
#include <doctest/doctest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "model/core/fork_join.hpp"

namespace test_fork_join {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using wtsim::core::ForkJoin;

TEST_CASE("fork-join: both parts run once per fork, with one and with two threads") {
  for (int threads : {1, 2}) {
    ForkJoin fj(threads);
    CHECK(fj.threads() == threads);
    long a = 0, b = 0;
    const int forks = 200000;  // back-to-back forks exercise the spin, claim and sleep paths
    for (int k = 0; k < forks; ++k) fj.run([&] { ++a; }, [&] { b += 2; });
    CHECK(a == forks);
    CHECK(b == 2L * forks);
  }
}

TEST_CASE("fork-join: with two threads the second part can run on another thread") {
  ForkJoin fj(2);
  const auto caller = std::this_thread::get_id();
  int on_worker = 0;
  for (int k = 0; k < 2000 && on_worker == 0; ++k) {
    std::thread::id id;
    // the caller part waits a little so that the worker claims the task first
    fj.run([] { std::this_thread::sleep_for(std::chrono::microseconds(50)); }, [&] { id = std::this_thread::get_id(); });
    if (id != caller) ++on_worker;
  }
  CHECK(on_worker > 0);
}

TEST_CASE("fork-join: exceptions reach the caller after both parts finished, the caller's first") {
  for (int threads : {1, 2}) {
    ForkJoin fj(threads);
    std::atomic<int> finished{0};
    CHECK_THROWS_WITH_AS(fj.run([] { throw std::runtime_error("caller part"); }, [&] { ++finished; }), "caller part",
                         std::runtime_error);
    CHECK(finished == 1);
    CHECK_THROWS_WITH_AS(fj.run([&] { ++finished; }, [] { throw std::logic_error("worker part"); }), "worker part",
                         std::logic_error);
    CHECK(finished == 2);
    CHECK_THROWS_WITH_AS(fj.run([] { throw std::runtime_error("first"); }, [] { throw std::runtime_error("second"); }),
                         "first", std::runtime_error);
    // still usable afterwards
    int x = 0;
    fj.run([&] { x += 1; }, [&] { x += 10; });
    CHECK(x == 11);
  }
  CHECK_THROWS_AS(ForkJoin(3), std::invalid_argument);
  CHECK_THROWS_AS(ForkJoin(0), std::invalid_argument);
  CHECK(ForkJoin::available_threads() >= 1);
}

}  // namespace test_fork_join

// Checks that one contact evaluation (EKP or Hertz + FASTSIM) performs no heap allocation, by
// counting calls of the replaced global operator new while the evaluation runs.
#include <doctest/doctest.h>

#include <cstdlib>
#include <new>

#include "contact_test_gaps.hpp"
#include "model/contact/contact_solver.hpp"

namespace {
thread_local bool counting = false;
thread_local long allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// Every form that can pair with the replaced delete must allocate with malloc too: the library's
// nothrow new (std::stable_sort's temporary buffer) freed by this delete is an
// alloc-dealloc mismatch under AddressSanitizer otherwise.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (counting) ++allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace wtsim::contact;

TEST_CASE("Contact evaluation does not allocate per call") {
  const auto gap = wtsim::contact::test::two_arc_rail_gap(8.5);
  const auto view = gap.view();
  ContactSolverSettings s;
  s.youngs_modulus = 2.1e11;
  s.poisson_ratio = 0.28;
  WheelRailContactSolver solver(s);
  const auto hz = HertzContact(0.5 / 0.46, 0.5 / 0.3, 2.1e11, 0.28).from_approach(70e-6);
  const Creepages cr{0.001, -0.002, 0.1};
  solver.evaluate_ekp(view, 70e-6, 0.0, WheelSide::left, cr, 0.3);  // warm-up outside the count
  allocations = 0;
  counting = true;
  double sum = 0.0;
  for (int i = 0; i < 10; ++i) {
    sum += solver.evaluate_ekp(view, 70e-6 + i * 1e-7, 0.003, WheelSide::right, cr, 0.3).fx;
    sum += solver.evaluate_hertz(hz, WheelSide::left, cr, 0.3).fy;
  }
  sum += solver.evaluate_ekp(view, -1e-6, 0.0, WheelSide::left, cr, 0.3).fx;  // no contact
  counting = false;
  CHECK(allocations == 0);
  CHECK(std::isfinite(sum));
}

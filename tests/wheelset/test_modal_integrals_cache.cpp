// The flexible wheelset's modal integrals (G, A, f, gravity sums) are stored with its basis in
// the modal cache: read back bitwise equal to the computation, and a model from a cached basis
// has bitwise the same right-hand side (implicit operator, constant accelerations) as one whose
// integrals are computed; an unreadable entry is rebuilt.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "io/case_file.hpp"
#include "io/modal_cache.hpp"
#include "io/wheelset_factory.hpp"
#include "model/wheelset/flexible_wheelset.hpp"
#include "model/wheelset/modal_integrals.hpp"

namespace test_modal_integrals_cache {  // file scope of its own: test files share unity batches

using namespace wtsim;

namespace {

bool bitwise_equal(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.size() == 0 || (a - b).cwiseAbs().maxCoeff() == 0.0);
}

void check_integrals(const wheelset::WheelsetModalIntegrals& a, const wheelset::WheelsetModalIntegrals& b) {
  CHECK(bitwise_equal(a.gyroscopic, b.gyroscopic));
  CHECK(bitwise_equal(a.convective, b.convective));
  CHECK(bitwise_equal(a.centrifugal_load, b.centrifugal_load));
  CHECK(bitwise_equal(a.gravity_shape_sum, b.gravity_shape_sum));
}

std::vector<system::Triplet> operator_of(const wheelset::FlexibleWheelset& w) {
  std::vector<system::Triplet> t;
  w.append_implicit_triplets(0, w.dof_count(), t);
  return t;
}

}  // namespace

TEST_CASE("modal cache: the wheelset modal integrals are cached with the basis, bitwise") {
  const auto dir = (std::filesystem::path(WTSIM_BINARY_DIR) / "test_integrals_cache").string();
  std::filesystem::remove_all(dir);
  const io::ModalCacheOptions cache{true, dir};
  const auto c = io::default_case({"wheelset.model=flexible", "wheelset.f_max=2500", "wheelset.mesh_size=0.04",
                                   "wheelset.tread_mesh_size=0.02", "wheelset.speed=83.33333333333333"});
  const auto first = io::wheelset_basis(c, cache);
  CHECK_FALSE(first.from_cache);
  const auto second = io::wheelset_basis(c, cache);
  REQUIRE(second.from_cache);
  const int m = second.basis->size();
  REQUIRE(second.basis->integrals.sized(m));
  // the stored integrals are the computed ones, bit for bit
  const auto direct = wheelset::modal_integrals(*second.basis, wheelset::node_major_shapes(*second.basis));
  check_integrals(second.basis->integrals, direct);
  CHECK(direct.gyroscopic.cwiseAbs().maxCoeff() > 0.0);
  CHECK(direct.convective.cwiseAbs().maxCoeff() > 0.0);
  CHECK(direct.centrifugal_load.cwiseAbs().maxCoeff() > 0.0);
  CHECK(direct.gravity_shape_sum.cwiseAbs().maxCoeff() > 0.0);

  // a model from the cached basis and one that computes its integrals: the same right-hand side
  auto bare = std::make_shared<wheelset::WheelsetModalBasis>(*second.basis);
  bare->integrals = {};
  const auto options = io::flexible_wheelset_options(c);
  REQUIRE(options.speed > 0.0);
  const wheelset::FlexibleWheelset cached(second.basis, options), computed(bare, options);
  CHECK(bitwise_equal(cached.gyroscopic(), computed.gyroscopic()));
  CHECK(bitwise_equal(cached.effective_stiffness(), computed.effective_stiffness()));
  CHECK(bitwise_equal(cached.effective_damping(), computed.effective_damping()));
  CHECK(bitwise_equal(cached.constant_acceleration(), computed.constant_acceleration()));
  const auto a = operator_of(cached), b = operator_of(computed);
  REQUIRE(a.size() == b.size());
  bool same = true;
  for (std::size_t k = 0; k < a.size(); ++k)
    same = same && a[k].row == b[k].row && a[k].col == b[k].col && a[k].value == b[k].value;
  CHECK(same);

  // an unreadable entry is rebuilt (with a note) and gives the same integrals again
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().rfind("wheelset-integrals-", 0) == 0) {
      std::ofstream(e.path(), std::ios::trunc) << "not a NetCDF file";
      ++entries;
    }
  REQUIRE(entries == 1);
  const auto third = io::wheelset_basis(c, cache);
  REQUIRE(third.basis->integrals.sized(m));
  check_integrals(third.basis->integrals, direct);
  const auto fourth = io::wheelset_basis(c, cache);  // the rewritten entry reads back
  check_integrals(fourth.basis->integrals, direct);
}

}  // namespace test_modal_integrals_cache

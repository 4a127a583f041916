// K_σ (centrifugal stress stiffening per Ω²) is stored with the flexible wheelset's basis in the
// modal cache: read back bitwise equal to the computation, and used by the model.
#include <doctest/doctest.h>

#include <filesystem>

#include "io/case_file.hpp"
#include "io/modal_cache.hpp"
#include "io/wheelset_factory.hpp"
#include "model/wheelset/flexible_wheelset.hpp"
#include "model/wheelset/stress_stiffening.hpp"

namespace test_stress_stiffness_cache {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

TEST_CASE("modal cache: the wheelset stress stiffening is cached with the basis and equals the computed K_sigma") {
  const auto dir = (std::filesystem::path(WTSIM_BINARY_DIR) / "test_stress_cache").string();
  std::filesystem::remove_all(dir);
  const io::ModalCacheOptions cache{true, dir};
  const std::vector<std::string> coarse = {"wheelset.model=flexible", "wheelset.f_max=2500", "wheelset.mesh_size=0.04",
                                           "wheelset.tread_mesh_size=0.02"};
  const auto c = io::default_case(coarse);
  const auto first = io::wheelset_basis(c, cache);
  CHECK_FALSE(first.from_cache);
  const auto second = io::wheelset_basis(c, cache);
  CHECK(second.from_cache);
  const int m = first.basis->size();
  REQUIRE(first.basis->stress_stiffness.rows() == m);
  REQUIRE(second.basis->stress_stiffness.rows() == m);
  // the stored matrix is the computed one, bit for bit (NetCDF doubles)
  const Eigen::MatrixXd direct = wheelset::centrifugal_stress_stiffness(*second.basis);
  CHECK((second.basis->stress_stiffness - direct).cwiseAbs().maxCoeff() == 0.0);
  CHECK(direct.cwiseAbs().maxCoeff() > 0.0);
  // the model at speed uses it: the same K_σ as from a basis without the cached matrix
  auto bare = std::make_shared<wheelset::WheelsetModalBasis>(*second.basis);
  bare->stress_stiffness.resize(0, 0);
  const auto options = io::flexible_wheelset_options(c);
  const wheelset::FlexibleWheelset cached(second.basis, options), computed(bare, options);
  CHECK((cached.stress_stiffness() - computed.stress_stiffness()).cwiseAbs().maxCoeff() == 0.0);
  // without stress stiffening no matrix is attached or used
  const auto off = io::wheelset_basis(io::default_case({"wheelset.model=flexible", "wheelset.f_max=2500",
                                                        "wheelset.mesh_size=0.04", "wheelset.tread_mesh_size=0.02",
                                                        "wheelset.stress_stiffening=false"}),
                                      cache);
  CHECK(off.basis->stress_stiffness.size() == 0);
}

}  // namespace test_stress_stiffness_cache

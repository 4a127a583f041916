// Modal cache entries store the basis shapes plain (no deflate filter) and are read straight into
// the basis matrices; an entry written deflated (by an older wtsim) is read back and rewritten
// plain. The restored shapes are bitwise those that were built.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "io/case_file.hpp"
#include "io/modal_cache.hpp"
#include "io/netcdf_dataset.hpp"
#include "io/netcdf_reader.hpp"
#include "io/rail_section_factory.hpp"
#include "io/wheelset_factory.hpp"

namespace test_modal_cache_storage {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {
/// Rewrites a cache entry with every variable through the deflate filter (the old format).
void rewrite_deflated(const std::string& path) {
  io::NetcdfReader in(path);
  const std::string key = in.attribute("", "cache_key");
  const std::string tmp = path + ".deflated";
  {
    io::NetcdfDataset out(tmp, true, "wtsim modal cache (deflated, as written before)");
    out.set_attribute("cache_key", key);
    std::vector<std::string> dims_done;
    for (const auto& name : in.variable_names()) {
      const auto dims = in.dimension_names(name);
      const auto shape = in.shape(name);
      for (std::size_t d = 0; d < dims.size(); ++d)
        if (std::find(dims_done.begin(), dims_done.end(), dims[d]) == dims_done.end()) {
          out.add_dimension(dims[d], shape[d]);
          dims_done.push_back(dims[d]);
        }
      out.add_variable(name, dims, in.read(name), "1", name, true);
    }
    out.close();
  }
  std::filesystem::rename(tmp, path);
}
}  // namespace

TEST_CASE("modal cache: wheelset shapes stored plain, read back bitwise; a deflated entry is rewritten plain") {
  const auto dir = (std::filesystem::path(WTSIM_BINARY_DIR) / "test_cache_storage_wheelset").string();
  std::filesystem::remove_all(dir);
  const io::ModalCacheOptions cache{true, dir};
  const auto c = io::default_case({"wheelset.model=flexible", "wheelset.f_max=2500", "wheelset.mesh_size=0.04",
                                   "wheelset.tread_mesh_size=0.02", "wheelset.stress_stiffening=false"});
  const auto built = io::wheelset_basis(c, cache);
  REQUIRE_FALSE(built.from_cache);
  CHECK_FALSE(io::NetcdfReader(built.cache_file).deflated("shapes"));
  const auto plain = io::wheelset_basis(c, cache);
  REQUIRE(plain.from_cache);
  CHECK((plain.basis->shapes - built.basis->shapes).cwiseAbs().maxCoeff() == 0.0);

  rewrite_deflated(built.cache_file);
  REQUIRE(io::NetcdfReader(built.cache_file).deflated("shapes"));
  const auto old_entry = io::wheelset_basis(c, cache);
  REQUIRE(old_entry.from_cache);
  CHECK((old_entry.basis->shapes - built.basis->shapes).cwiseAbs().maxCoeff() == 0.0);
  CHECK_FALSE(io::NetcdfReader(built.cache_file).deflated("shapes"));  // rewritten once
  CHECK(io::wheelset_basis(c, cache).from_cache);
}

TEST_CASE("modal cache: rail shapes stored plain, read back bitwise; a deflated entry is rewritten plain") {
  const auto dir = (std::filesystem::path(WTSIM_BINARY_DIR) / "test_cache_storage_rail").string();
  std::filesystem::remove_all(dir);
  const io::ModalCacheOptions cache{true, dir};
  const auto c = io::default_case({"track.model=flexible", "track.rail.section=timoshenko", "track.window_length=6.0",
                                   "track.rail.f_max=2000"});
  const auto built = io::rail_basis(c, cache);
  REQUIRE_FALSE(built.from_cache);
  CHECK_FALSE(io::NetcdfReader(built.cache_file).deflated("pair_shape"));
  const auto plain = io::rail_basis(c, cache);
  REQUIRE(plain.from_cache);
  CHECK((plain.basis->pair_shapes() - built.basis->pair_shapes()).cwiseAbs().maxCoeff() == 0.0);

  rewrite_deflated(built.cache_file);
  REQUIRE(io::NetcdfReader(built.cache_file).deflated("pair_shape"));
  const auto old_entry = io::rail_basis(c, cache);
  REQUIRE(old_entry.from_cache);
  CHECK((old_entry.basis->pair_shapes() - built.basis->pair_shapes()).cwiseAbs().maxCoeff() == 0.0);
  CHECK_FALSE(io::NetcdfReader(built.cache_file).deflated("pair_shape"));
}

}  // namespace test_modal_cache_storage

// The contact geometry table through the modal cache (io/contact_table_cache.hpp): an entry read
// back gives the built table bit for bit (every column, NaN fill values included); a corrupt
// entry is rebuilt, an unwritable cache still gives the table, a disabled cache writes nothing,
// and any input of the table changes the key.
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/contact_table_cache.hpp"
#include "model/geometry/s1002_wheel.hpp"
#include "model/geometry/uic60_rail.hpp"

namespace test_contact_table_cache {  // file scope of its own: test files share unity batches (cmake/sanitize_unity.cmake)

using namespace wtsim;

namespace {

contact::ContactTableOptions small_table() {
  contact::ContactTableOptions o;  // ±3 mm: rows with and without a second (flange) contact stay cheap
  o.dy_min = -3e-3;
  o.dy_max = 3e-3;
  o.dy_step = 0.25e-3;
  return o;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
bool same_bits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void check_bitwise_equal(const contact::ContactGeometryTable& a, const contact::ContactGeometryTable& b) {
  CHECK(same_bits(a.dy(), b.dy()));
  CHECK(same_bits(a.roll(), b.roll()));
  CHECK(same_bits(a.vertical(), b.vertical()));
  CHECK(same_bits(a.delta_r(), b.delta_r()));
  CHECK(same_bits(a.s_grid(), b.s_grid()));
  for (const auto w : {contact::WheelSide::left, contact::WheelSide::right}) {
    const double ya = a.rail_origin_y(w), yb = b.rail_origin_y(w);
    CHECK(std::memcmp(&ya, &yb, sizeof(double)) == 0);
    int columns = 0;
    contact::ContactTableSide::for_each_column(a.side(w), [&](const char* name, const auto& column, bool) {
      ++columns;
      bool equal = false;
      contact::ContactTableSide::for_each_column(b.side(w), [&](const char* other, const auto& column_b, bool) {
        if constexpr (std::is_same_v<decltype(column), decltype(column_b)>)
          if (std::strcmp(name, other) == 0) equal = same_bits(column, column_b);
      });
      INFO("column " << name);
      CHECK(equal);
    });
    CHECK(columns == contact::ContactTableSide::column_count);
  }
}

}  // namespace

TEST_CASE("contact table cache: the cached table equals the built one bitwise, with corrupt, unwritable and disabled caches") {
  const auto root = std::filesystem::path(WTSIM_BINARY_DIR) / "test_contact_table_cache";
  std::filesystem::remove_all(root);
  const auto wheel = geometry::make_s1002_profile();
  const auto rail = geometry::make_uic60_head_profile();
  const geometry::WheelRailSetup setup;
  const auto options = small_table();
  const contact::ContactGeometryTable built(wheel, rail, setup, options);
  // the table has rows with a second contact (NaN elsewhere): the fill values round-trip as well
  const auto& left = built.side(contact::WheelSide::left);
  REQUIRE(std::count(left.has_second.begin(), left.has_second.end(), 1) > 0);
  REQUIRE(std::count(left.has_second.begin(), left.has_second.end(), 0) > 0);

  const io::ModalCacheOptions first{true, (root / "a").string()};
  const auto written = io::cached_contact_table(wheel, rail, setup, options, first);
  CHECK_FALSE(written.from_cache);
  REQUIRE(std::filesystem::exists(written.cache_file));
  check_bitwise_equal(*written.table, built);

  // read back (a second cache directory holding the same entry: the process keeps the last table per directory)
  const io::ModalCacheOptions second{true, (root / "b").string()};
  std::filesystem::create_directories(second.directory);
  const auto entry = io::cached_contact_table(wheel, rail, setup, options, {false, ""});  // disabled: nothing written
  CHECK(entry.cache_file.empty());
  CHECK_FALSE(entry.from_cache);
  const std::string path_b = io::cache_entry_path(second, "contact-table", io::contact_table_cache_key(wheel, rail, setup, options));
  std::filesystem::copy_file(written.cache_file, path_b);
  const auto read = io::cached_contact_table(wheel, rail, setup, options, second);
  CHECK(read.from_cache);
  CHECK(read.cache_file == path_b);
  check_bitwise_equal(*read.table, built);
  // the lookups of the restored table are those of the built one
  auto ws_a = built.make_workspace(), ws_b = read.table->make_workspace();
  contact::ContactSample sa, sb;
  built.lookup(contact::WheelSide::right, 1.234e-3, ws_a, sa);
  read.table->lookup(contact::WheelSide::right, 1.234e-3, ws_b, sb);
  CHECK(sa.gap.contact_angle == sb.gap.contact_angle);
  CHECK(sa.wheel_y == sb.wheel_y);

  // a corrupt entry: a note, then the table is rebuilt and the entry replaced
  const io::ModalCacheOptions corrupt{true, (root / "c").string()};
  std::filesystem::create_directories(corrupt.directory);
  const std::string path_c = io::cache_entry_path(corrupt, "contact-table", io::contact_table_cache_key(wheel, rail, setup, options));
  std::ofstream(path_c) << "not a NetCDF file";
  const auto rebuilt = io::cached_contact_table(wheel, rail, setup, options, corrupt);
  CHECK_FALSE(rebuilt.from_cache);
  check_bitwise_equal(*rebuilt.table, built);
  CHECK(std::filesystem::file_size(path_c) > 1000);

  // an unwritable cache (the directory is a file): a warning, and the table all the same
  std::ofstream(root / "file") << "x";
  const auto unwritable = io::cached_contact_table(wheel, rail, setup, options, {true, (root / "file").string()});
  CHECK_FALSE(unwritable.from_cache);
  check_bitwise_equal(*unwritable.table, built);
  std::filesystem::remove_all(root);
}

TEST_CASE("contact table cache: every input of the table is in the key") {
  const auto wheel = geometry::make_s1002_profile();
  const auto rail = geometry::make_uic60_head_profile();
  const geometry::WheelRailSetup setup;
  const auto options = small_table();
  const std::string key = io::contact_table_cache_key(wheel, rail, setup, options);
  CHECK(key == io::contact_table_cache_key(wheel, rail, setup, options));
  auto other_setup = setup;
  other_setup.rail_inclination = 1.0 / 20.0;
  CHECK(key != io::contact_table_cache_key(wheel, rail, other_setup, options));
  auto other_options = options;
  other_options.gap_step = 0.05e-3;
  CHECK(key != io::contact_table_cache_key(wheel, rail, setup, other_options));
  other_options = options;
  other_options.solve_roll = false;
  CHECK(key != io::contact_table_cache_key(wheel, rail, setup, other_options));
  // one sample of the rail profile moved by 1 nm
  std::vector<double> y(rail.y_samples().begin(), rail.y_samples().end()), z(rail.z_samples().begin(), rail.z_samples().end());
  z[z.size() / 2] += 1e-9;
  const geometry::ProfileCurve worn(y, z);
  CHECK(key != io::contact_table_cache_key(wheel, worn, setup, options));
  CHECK(key != io::contact_table_cache_key(rail, wheel, setup, options));
}

}  // namespace test_contact_table_cache

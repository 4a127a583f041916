#include "io/contact_table_cache.hpp"

#include <mutex>

#include "io/netcdf_dataset.hpp"
#include "io/sha256.hpp"

namespace wtsim::io {
namespace {

using contact::ContactGeometryTable;
using contact::ContactTableColumns;
using contact::ContactTableSide;

/// SHA-256 of the sample bytes (y then z): equal exactly for bitwise-equal profiles, and cheap
/// (formatting the ~10^4 samples as %.17g text cost 1e8 instructions).
std::string samples_sha256(const geometry::ProfileCurve& p) {
  std::string bytes;
  for (const auto samples : {p.y_samples(), p.z_samples()})
    bytes.append(reinterpret_cast<const char*>(samples.data()), samples.size() * sizeof(double));
  return sha256_hex(bytes);
}

const char* const kSideName[2] = {"left", "right"};

void write_entry(const std::string& path, const std::string& key, const ContactGeometryTable& t) {
  write_cache_entry(path, "wtsim modal cache: contact geometry table", key, [&](NetcdfDataset& nc) {
    nc.add_dimension("row", t.rows());
    nc.add_dimension("s", t.s_grid().size());
    const auto put = [&](const std::string& name, std::span<const double> v, const std::vector<std::string>& dims) {
      nc.add_variable(name, dims, std::vector<double>(v.begin(), v.end()), "SI", "contact table column " + name, false);
    };
    put("dy", t.dy(), {"row"});
    put("roll", t.roll(), {"row"});
    put("vertical", t.vertical(), {"row"});
    put("delta_r", t.delta_r(), {"row"});
    put("s_grid", t.s_grid(), {"s"});
    for (int w = 0; w < 2; ++w) {
      const auto side = static_cast<contact::WheelSide>(w);
      const std::string prefix = std::string(kSideName[w]) + "_";
      nc.set_attribute(prefix + "rail_origin_y", key_number(t.rail_origin_y(side)));
      ContactTableSide::for_each_column(t.side(side), [&](const char* name, const auto& column, bool per_s) {
        const std::vector<double> v(column.begin(), column.end());  // int flags stored exactly as doubles
        put(prefix + name, v, per_s ? std::vector<std::string>{"row", "s"} : std::vector<std::string>{"row"});
      });
    }
  });
}

/// The table from an entry whose key matched; throws when a column is missing or mis-sized.
std::shared_ptr<const ContactGeometryTable> read_entry(const NetcdfReader& nc, const geometry::WheelRailSetup& setup,
                                                       const contact::ContactTableOptions& options) {
  ContactTableColumns c;
  c.dy = nc.read("dy");
  c.roll = nc.read("roll");
  c.vertical = nc.read("vertical");
  c.delta_r = nc.read("delta_r");
  c.s = nc.read("s_grid");
  for (int w = 0; w < 2; ++w) {
    const std::string prefix = std::string(kSideName[w]) + "_";
    c.rail_origin_y[w] = std::stod(nc.attribute("", prefix + "rail_origin_y"));  // %.17g text: exact
    ContactTableSide::for_each_column(c.side[w], [&](const char* name, auto& column, bool) {
      const auto v = nc.read(prefix + name);
      column.assign(v.begin(), v.end());
    });
  }
  return std::make_shared<const ContactGeometryTable>(setup, options, std::move(c));
}

}  // namespace

std::string contact_table_cache_key(const geometry::ProfileCurve& wheel, const geometry::ProfileCurve& rail,
                                    const geometry::WheelRailSetup& setup, const contact::ContactTableOptions& o) {
  std::string key = "wtsim contact geometry table v" + std::to_string(contact::kContactTableConstructionVersion) + "\n";
  const std::pair<const char*, double> numbers[] = {
      {"gauge", setup.gauge},
      {"gauge_measuring_depth", setup.gauge_measuring_depth},
      {"back_to_back", setup.back_to_back},
      {"tape_circle_offset", setup.tape_circle_offset},
      {"nominal_rolling_radius", setup.nominal_rolling_radius},
      {"rail_inclination", setup.rail_inclination},
      {"dy_min", o.dy_min},
      {"dy_max", o.dy_max},
      {"dy_step", o.dy_step},
      {"gap_half_width", o.gap_half_width},
      {"gap_step", o.gap_step},
      {"search_spacing", o.search_spacing},
      {"sample_spacing", o.sample_spacing},
      {"second_contact_gap", o.second_contact_gap},
      {"second_contact_prominence", o.second_contact_prominence},
      {"jump_threshold", o.jump_threshold},
      {"flange_contact_angle", o.flange_contact_angle},
  };
  for (const auto& [name, v] : numbers) key += std::string(name) + " = " + key_number(v) + "\n";
  key += std::string("solve_roll = ") + (o.solve_roll ? "true" : "false") + "\n";
  key += "wheel_profile_samples = " + std::to_string(wheel.y_samples().size()) + " sha256 " + samples_sha256(wheel) + "\n";
  key += "rail_profile_samples = " + std::to_string(rail.y_samples().size()) + " sha256 " + samples_sha256(rail) + "\n";
  return key;
}

ContactTableBuild cached_contact_table(const geometry::ProfileCurve& wheel, const geometry::ProfileCurve& rail,
                                       const geometry::WheelRailSetup& setup,
                                       const contact::ContactTableOptions& options, const ModalCacheOptions& cache) {
  static std::mutex guard;
  static std::string last_key;
  static std::shared_ptr<const ContactGeometryTable> last_table;
  ContactTableBuild r;
  const std::string key = contact_table_cache_key(wheel, rail, setup, options);
  const std::lock_guard<std::mutex> lock(guard);
  if (cache.enabled) r.cache_file = cache_entry_path(cache, "contact-table", key);
  const std::string kept_key = key + "cache entry = " + r.cache_file + "\n";  // per cache directory
  if (last_table && kept_key == last_key) {
    r.table = last_table;
    return r;
  }
  if (cache.enabled) {
    if (auto nc = open_cache_entry(r.cache_file, key)) {
      try {
        r.table = read_entry(*nc, setup, options);
        r.from_cache = true;
      } catch (const std::exception& e) {
        note_unusable_cache_entry(r.cache_file, e.what());
      }
    }
  }
  if (!r.table) {
    r.table = std::make_shared<const ContactGeometryTable>(wheel, rail, setup, options);
    if (cache.enabled) write_entry(r.cache_file, key, *r.table);
  }
  last_table = r.table;
  last_key = kept_key;
  return r;
}

}  // namespace wtsim::io

#pragma once
/// The contact geometry table (model/contact/contact_geometry_table.hpp) through the modal
/// cache: an entry "contact-table-<hash>.nc" keyed by everything the table depends on (the
/// wheel and rail profile samples, the wheel–rail setup, the table options and the construction
/// version) holds every column, read back bitwise. Building the table was ≈ 1.4e9 instructions
/// of a cached full-model set-up (docs/performance.md). Unreadable entries are rebuilt and
/// replaced, an unwritable cache gives one warning (io/modal_cache.hpp); `--no-cache` builds it.
#include <memory>
#include <string>

#include "io/modal_cache.hpp"
#include "model/contact/contact_geometry_table.hpp"

namespace wtsim::io {

struct ContactTableBuild {
  std::shared_ptr<const contact::ContactGeometryTable> table;
  bool from_cache = false;  ///< read from the cache entry (false: built in this call, or kept from the previous call)
  std::string cache_file;   ///< "" when the cache is disabled
};

/// Canonical text of every input of the table (the cache key).
std::string contact_table_cache_key(const geometry::ProfileCurve& wheel, const geometry::ProfileCurve& rail,
                                    const geometry::WheelRailSetup& setup, const contact::ContactTableOptions& options);

/// The table for the same wheel and rail profile on both sides. The last table of this process
/// is kept as well (the members of a sweep are validated one after the other and share it).
ContactTableBuild cached_contact_table(const geometry::ProfileCurve& wheel, const geometry::ProfileCurve& rail,
                                       const geometry::WheelRailSetup& setup,
                                       const contact::ContactTableOptions& options, const ModalCacheOptions& cache);

}  // namespace wtsim::io

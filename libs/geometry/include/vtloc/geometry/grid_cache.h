#pragma once
// An on-disk cache of grid backends, so that the next run on the same mesh and grid options
// reads the nodes instead of building them.
//
// One file per (mesh, options): `grid-<key>.bin` where the key is a 128-bit hash of the format
// version, the mesh's vertices and faces (as the exact backend holds them) and every option that
// changes a node value (cell size or resolution, margin, signing, band, coarse factor). The file
// repeats what it was built from (counts, options, key) and ends with a checksum of the nodes; a
// file that does not match in every respect (corrupt, truncated, another version) is rebuilt and
// replaced, with a warning. Writers write a temporary file in the same directory and rename it
// over the final name, so readers never see a partial file and concurrent writers of the same
// key leave one complete file.
#include <filesystem>
#include <memory>
#include <string>

#include "vtloc/geometry/grid_backend.h"

namespace vtloc::geometry {

/// $VTLOC_CACHE_DIR when set and not empty; else $XDG_CACHE_HOME/vtloc; else ~/.cache/vtloc
/// ($HOME); empty when none of them is set.
std::filesystem::path default_cache_dir();

struct GridCacheOutcome {
  enum class Status {
    off,       // no directory given: built, not stored
    hit,       // read from the cache
    stored,    // not in the cache: built and stored
    rebuilt,   // the cached file was unusable (see warning): built and replaced
    unstored,  // built, but the cache could not be written (see warning)
  };
  Status status = Status::off;
  std::filesystem::path file;
  std::string warning;  // empty unless something was wrong with the cache
};

const char* to_string(GridCacheOutcome::Status status);

/// The grid of `exact` with `options`, from `cache_dir` when it holds it, else built (and
/// stored there). An empty cache_dir switches the cache off. Problems with the cache never fail
/// the call: they are reported in outcome.warning and the grid is built.
std::shared_ptr<const GridBackend> load_or_build_grid(std::shared_ptr<const ExactBackend> exact,
                                                      const GridOptions& options,
                                                      const std::filesystem::path& cache_dir,
                                                      GridCacheOutcome& outcome);

}  // namespace vtloc::geometry

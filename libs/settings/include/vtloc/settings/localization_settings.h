#pragma once
// Reading the library's assemblies from a ResourceFinder, one group per role: localisation
// (mupf::LocalizationSetup: [filter], the measurement model and prior, and [localize], the
// schedule and preprocessing; the top-level backend keys), tracking ([tracking],
// mupf::TrackingSetup) and matching ([matching], mupf::MatchingSetup). Used by the localizer
// daemon and by `vtloc-localize --config`, so that both read a file the same way. Fallbacks are
// the values already in the structs (the library's defaults); a bad key, or a key its role
// cannot use, throws ConfigError naming file, group and key.
#include <string>
#include <vector>

#include "vtloc/geometry/pose.h"
#include "vtloc/mupf/localization_setup.h"
#include "vtloc/mupf/tracking_setup.h"
#include "vtloc/ports/resource_finder.h"
#include "vtloc/ports/settings_reader.h"

namespace vtloc::settings {

/// ports::SettingsReader for one group, plus Eigen vectors; `top` locates errors that concern the
/// whole group (e.g. FilterConfig::validate()).
struct GroupReader : ports::SettingsReader {
  GroupReader(const ports::ResourceFinder& top_rf, ports::ResourceFinder group_rf,
              std::string group_name)
      : SettingsReader(std::move(group_rf), std::move(group_name)), top(top_rf) {}
  const ports::ResourceFinder& top;
  const ports::ResourceFinder& rf = finder();

  geometry::Vector3 vec3(const std::string& key, const geometry::Vector3& fallback) const;
  geometry::Vector6 vec6_non_negative(const std::string& key,
                                      const geometry::Vector6& fallback) const;
};

const std::vector<std::string>& backend_keys();   // top level: backend, grid_cell, grid_margin
const std::vector<std::string>& filter_keys();    // [filter]
const std::vector<std::string>& localize_keys();  // [localize]
const std::vector<std::string>& tracking_keys();  // [tracking] (the library's part of it)
const std::vector<std::string>& matching_keys();  // [matching]

/// The top-level backend keys over `fallback`.
mupf::BackendSetup read_backend(const ports::ResourceFinder& rf, mupf::BackendSetup fallback);

/// [filter] and [localize] over the values in `setup` (unknown keys refused); particles are
/// bounded by max_particles.
void read_localization(const ports::ResourceFinder& rf, mupf::LocalizationSetup& setup,
                       int max_particles);

/// [tracking] over the values in `setup` (the caller validates the group's keys: a daemon adds
/// its own); particles are bounded by max_particles.
void read_tracking(const GroupReader& g, mupf::TrackingSetup& setup, int max_particles);
/// [matching] over the values in `setup` (the caller validates the keys: matching_keys()).
void read_matching(const GroupReader& g, mupf::MatchingSetup& setup);

}  // namespace vtloc::settings

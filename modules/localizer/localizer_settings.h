#pragma once
// Everything vtloc-localizer reads from its ResourceFinder, validated once into plain structs
// (mupf's LocalizationSetup, the one assembly vtloc-localize uses too, plus the module's own
// limits). Unknown keys, wrong
// types and out-of-range values throw (ConfigError or std::invalid_argument) with one line that
// names the file, the group and the key.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vtloc/mupf/filter_config.h"
#include "vtloc/mupf/localization_setup.h"
#include "vtloc/mupf/tracking_setup.h"
#include "vtloc/ports/resource_finder.h"

namespace vtloc::localizer {

/// Tactile tracking ([tracking] group): the library's assembly (mupf::TrackingSetup) plus how
/// the module integrates the hand's velocity messages.
struct TrackingSettings {
  mupf::TrackingSetup setup;
  /// s between two velocity messages' times beyond which the gap is not integrated (the hand's
  /// motion there is unknown); max_dt bounds one message's interval and a cycle's process time.
  double velocity_timeout = 0.5;
  double max_dt = 0.5;
  /// Inputs the tracker does not believe: a hand faster than these (m/s, rad/s) is a sensor or
  /// sender fault (its message is ignored), and a contact set with a point farther than
  /// contact_gate from the estimate's position cannot be on the object.
  double max_speed = 2.0;
  double max_angular_speed = 2.0 * 3.141592653589793;
  double contact_gate = 0.5;
};

struct LocalizerSettings {
  std::string name = "vtloc-localizer";   // port prefix: /<name>/cloud:i, ...
  std::string mesh = "thesis_box";        // preset name or mesh file
  std::optional<double> mesh_size;        // rescale a mesh file to this largest side (m)
  mupf::BackendSetup backend;             // grid | exact, cell, margin
  double period = 0.02;                   // s between module cycles
  std::size_t max_cloud_points = 200000;  // larger clouds are refused (bounded memory)
  std::size_t max_contacts = 64;
  /// RPC localize uses the union of the last localize_clouds clouds received (the object is still
  /// while it is localised: several sparse clouds make one denser one).
  std::size_t localize_clouds = 1;
  int max_particles = 20000;             // bound for set-particles
  double max_coordinate = 10.0;          // m; points farther from the origin are dropped
  double publish_period = 0.1;           // s between repeated estimate:o writes (0: changes only)
  std::filesystem::path output_dir;      // canonical; recordings go inside it (key default ".")
  std::size_t max_record_clouds = 1000;  // clouds written per recording (rows go on)

  // One group per role, the library's assemblies (their defaults are the fallbacks): [filter]
  // and [localize] the localisation ([filter] is also the tracking's measurement model),
  // [tracking] and [matching]. prior_center_from_data: no prior_center.
  mupf::LocalizationSetup localization;
  TrackingSettings tracking;
  mupf::MatchingSetup matching;
};

/// Reads and validates the settings. The file's keys, the command line's --key and
/// --group::key all go through the same validation.
LocalizerSettings read_settings(const ports::ResourceFinder& rf);

/// The keys accepted at the top level and in [tracking] ([filter], [localize], [matching]:
/// settings::filter_keys(), localize_keys(), matching_keys()).
const std::vector<std::string>& top_level_keys();
const std::vector<std::string>& tracking_keys();

}  // namespace vtloc::localizer

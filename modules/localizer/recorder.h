#pragma once
// The localizer's record of a run (RPC record-start NAME / record-stop), in the layout
// vtloc-experiment exports: NAME/steps.csv (one row per filter step: time, mode, estimate, N_eff,
// points and contacts used), NAME/cloud_NNN.ply (each cloud received, its time in
// NAME/clouds.csv) and NAME/contacts.csv (each contact set received). NAME is confined to the
// module's output directory as the viewer's snapshots are; at most max_clouds clouds are written
// per recording (the rows go on).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::localizer {

struct RecordedStep {
  double time = 0.0;                 // s since record-start (the module's clock)
  std::optional<double> robot_time;  // the last velocity message's stamp, if any
  std::string mode;                  // localize | contacts | prediction
  geometry::Pose estimate;
  double effective_sample_size = 0.0;
  std::size_t points = 0;    // visual points used by the step
  std::size_t contacts = 0;  // contact points used by the step
};

class Recorder {
 public:
  explicit Recorder(std::filesystem::path output_dir, std::size_t max_clouds = 1000)
      : output_dir_(std::move(output_dir)), max_clouds_(max_clouds) {}

  /// Starts recording into output_dir/name (created; an existing steps.csv is refused, so a
  /// record is never overwritten). Throws std::invalid_argument with the reason.
  void start(const std::string& name);
  /// Stops; returns the number of step rows written. No-op when not recording.
  std::size_t stop();

  bool active() const { return steps_.is_open(); }
  const std::filesystem::path& folder() const { return folder_; }
  std::size_t rows() const { return rows_; }
  std::size_t clouds() const { return clouds_; }

  void step(const RecordedStep& s);
  void cloud(double time, const std::vector<geometry::Vector3>& points);
  void contacts(double time, const std::vector<geometry::Vector3>& points);

 private:
  std::filesystem::path output_dir_;
  std::size_t max_clouds_;
  std::filesystem::path folder_;
  std::ofstream steps_, contacts_, clouds_index_;
  std::size_t rows_ = 0, clouds_ = 0, contact_sets_ = 0;
};

}  // namespace vtloc::localizer

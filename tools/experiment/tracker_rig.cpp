#include "tracker_rig.h"

#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/groundtruth/board_texture.h"

namespace vtloc::experiment {

namespace {

sim::ColourCameraConfig camera_config() {
  sim::ColourCameraConfig c;
  c.noise_sigma = 2.0;  // vtloc-simulator's [rgb] noise
  return c;
}

groundtruth::BoardTrackerConfig tracker_config(const geometry::TriangleMesh& object) {
  groundtruth::BoardTrackerConfig t;
  const sim::ColourCameraConfig c = camera_config();
  t.camera = groundtruth::camera_model(c.intrinsics, c.pose);
  t.estimate.min_markers = 4;  // vtloc-gtruth-tracker's default
  t.object_in_board = groundtruth::sheet_to_object(t.board, geometry::bounding_box(object).sizes());
  return t;
}

}  // namespace

TrackerRig::TrackerRig(const geometry::TriangleMesh& object, std::uint64_t seed)
    : camera_(camera_config(), seed ^ 0x94d049bb133111ebULL), tracker_(tracker_config(object)) {
  camera_.set_object_texture(groundtruth::board_on_object(
      groundtruth::BoardTexture(tracker_.config().board), tracker_.config().object_in_board));
}

bool TrackerRig::due(double time) {
  if (time + 1e-9 < next_) return false;
  next_ = time + kPeriod;
  return true;
}

std::optional<geometry::Pose> TrackerRig::track(const sim::World& world) {
  const sim::RgbdImage image = camera_.capture(world);
  const groundtruth::ImageView view{image.width, image.height, 3, 0, image.rgb.data()};
  const auto tracked = tracker_.track(view, image.time);
  if (!tracked) return std::nullopt;
  return tracked->object_in_root;
}

}  // namespace vtloc::experiment

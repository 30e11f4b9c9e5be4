// The tracker's assembly against the rendered truth: the object's pose is the board's through
// the offset, a blank image gives none and says why, a wrong size is refused, and with
// smoothing on the pose lags a jump and restarts when time does not advance.
#include "vtloc/groundtruth/board_tracker.h"

#include <gtest/gtest.h>

#include "vtloc/geometry/metrics.h"
#include "vtloc/groundtruth/synthetic.h"

namespace vtloc::groundtruth {
namespace {

using geometry::Pose;
using geometry::Vector3;

const Vector3 kBox{0.24, 0.17, 0.055};

BoardTrackerConfig config() {
  BoardTrackerConfig c;
  c.camera.fx = c.camera.fy = 420.0;
  c.camera.cx = 319.5, c.camera.cy = 239.5, c.camera.width = 640, c.camera.height = 480;
  c.camera.pose = geometry::look_at({-0.06, -0.034, 0.33}, {-0.40, 0.0, -0.07});
  c.object_in_board = sheet_to_object(c.board, kBox);
  return c;
}

// The image of the board glued on the object at `object`.
GrayImage image_of(const BoardTrackerConfig& c, const Pose& object) {
  return render_board(c.board, c.camera, object * c.object_in_board.inverse());
}

const Pose kObject = Pose::from_euler_zyx({-0.40, 0.0, -0.0725}, 2.17, 0, 0);

TEST(BoardTracker, ObjectPoseThroughTheOffset) {
  const BoardTrackerConfig c = config();
  BoardTracker tracker(c);
  const auto tracked = tracker.track(image_of(c, kObject).view(), 1.0);
  ASSERT_TRUE(tracked);
  EXPECT_LT(geometry::translation_error(tracked->object_in_root, kObject), 0.001);
  EXPECT_LT(geometry::rotation_error(tracked->object_in_root, kObject), 0.3 * M_PI / 180);
  EXPECT_TRUE(tracker.why().empty());
  // Another offset moves the object by it.
  Pose shifted = c.object_in_board;
  shifted.position.x() += 0.01;
  tracker.set_offset(shifted);
  const auto moved = tracker.track(image_of(c, kObject).view(), 2.0);
  ASSERT_TRUE(moved);
  const Vector3 expected = (tracked->board.board_in_root * shifted).position;
  EXPECT_LT((moved->object_in_root.position - expected).norm(), 1e-9);
}

TEST(BoardTracker, NoBoardNoPoseAndWhy) {
  const BoardTrackerConfig c = config();
  BoardTracker tracker(c);
  GrayImage blank;
  blank.width = 640, blank.height = 480;
  blank.pixels.assign(640 * 480, 128);
  EXPECT_FALSE(tracker.track(blank.view(), 1.0));
  EXPECT_NE(tracker.why().find("board not seen"), std::string::npos) << tracker.why();
  GrayImage small;
  small.width = 320, small.height = 240;
  small.pixels.assign(320 * 240, 128);
  EXPECT_THROW(tracker.track(small.view(), 2.0), std::invalid_argument);
}

TEST(BoardTracker, SmoothingLagsAJumpAndRestartsWhenTimeGoesBack) {
  BoardTrackerConfig c = config();
  c.smoothing = SmootherConfig{};
  BoardTracker tracker(c);
  Pose jumped = kObject;
  jumped.position.x() += 0.02;
  const GrayImage at_rest = image_of(c, kObject), after = image_of(c, jumped);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(tracker.track(at_rest.view(), 0.1 * i));
  const auto smoothed = tracker.track(after.view(), 1.0);
  ASSERT_TRUE(smoothed);
  const double moved = smoothed->object_in_root.position.x() - kObject.position.x();
  EXPECT_GT(moved, 0.001);  // towards the measurement ...
  EXPECT_LT(moved, 0.019);  // ... but not all the way (a gain of about 0.8 here)
  // A time that does not advance: the first measurement after is taken as it is.
  const auto restarted = tracker.track(after.view(), 0.5);
  ASSERT_TRUE(restarted);
  EXPECT_LT(geometry::translation_error(restarted->object_in_root, jumped), 0.001);
}

}  // namespace
}  // namespace vtloc::groundtruth

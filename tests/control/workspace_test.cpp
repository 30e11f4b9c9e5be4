// The workspace guard of the control phases: the thesis box pushed towards the robot again and
// again is refused before a push would take it past the table's edge.
#include "vtloc/control/workspace.h"

#include <gtest/gtest.h>

#include "vtloc/sim/scenario.h"

namespace vtloc::control {
namespace {

using geometry::Vector3;

TEST(Workspace, DefaultIsTheThesisTableLessAMargin) {
  // The default bounds, derived from the simulated thesis table: its top's footprint in the
  // root frame (root = world rotated by pi about z, 0.6 m up), 10 cm inside on each side.
  const sim::Scenario s = sim::thesis_scenario(sim::box_mesh(0.24, 0.17, 0.055));
  const sim::TableConfig& t = s.table;
  const Vector3 near_corner = s.root_in_world.inverse().transform(
      t.top_centre_world + Vector3(t.length / 2, t.width / 2, 0));
  const Vector3 far_corner = s.root_in_world.inverse().transform(
      t.top_centre_world - Vector3(t.length / 2, t.width / 2, 0));
  const Workspace w;
  EXPECT_NEAR(w.min.x(), std::min(near_corner.x(), far_corner.x()) + 0.10, 1e-9);
  EXPECT_NEAR(w.max.x(), std::max(near_corner.x(), far_corner.x()) - 0.10, 1e-9);
  EXPECT_NEAR(w.min.y(), std::min(near_corner.y(), far_corner.y()) + 0.10, 1e-9);
  EXPECT_NEAR(w.max.y(), std::max(near_corner.y(), far_corner.y()) - 0.10, 1e-9);
  const double top = near_corner.z();
  EXPECT_NEAR(w.min.z(), top - 0.05, 1e-9);
  EXPECT_NEAR(w.max.z(), top + 0.20, 1e-9);
  EXPECT_TRUE(w.contains(s.object.initial_pose.position + Vector3(0, 0, top + 0.03)));
}

TEST(Workspace, RepeatedPushesAreRefusedBeforeTheEdge) {
  const Workspace w;
  const Vector3 push(0.17, 0.0, 0.0);  // the default push, towards the robot (+x)
  Vector3 box(-0.40, 0.0, -0.07);      // the thesis box
  int accepted = 0;
  std::optional<std::string> why;
  while (!(why = w.refusal(box, push))) {
    box += push;
    ++accepted;
    ASSERT_LT(accepted, 10);
  }
  // -0.40 -> -0.23 -> -0.06; a third push would end at 0.11, beyond max x -0.05.
  EXPECT_EQ(accepted, 2);
  EXPECT_NE(why->find("(0.110 0.000 -0.070)"), std::string::npos) << *why;
  EXPECT_NE(why->find("reset"), std::string::npos) << *why;
  // An object already outside (fallen, or pushed by hand) is refused whatever the motion.
  const auto outside = w.refusal(Vector3(0.2, 0, -0.5), Vector3::Zero());
  ASSERT_TRUE(outside);
  EXPECT_NE(outside->find("the object is at (0.200 0.000 -0.500)"), std::string::npos);
  // Edges belong to the workspace.
  EXPECT_TRUE(w.contains(w.min));
  EXPECT_TRUE(w.contains(w.max));
  EXPECT_FALSE(w.contains(w.max + Vector3(0, 1e-9, 0)));
}

}  // namespace
}  // namespace vtloc::control

// The visuo-tactile correction uses the full rigid transform.
#include "vtloc/mupf/mismatch_correction.h"

#include <gtest/gtest.h>

using namespace vtloc;

TEST(MismatchCorrection, MapsTactileFrameOntoVisualFrame) {
  const geometry::Pose vis = geometry::Pose::from_euler_zyx({0.40, 0.05, 0.10}, 0.3, 0.1, -0.2);
  const geometry::Pose tac = geometry::Pose::from_euler_zyx({0.43, 0.02, 0.12}, 0.2, 0.15, -0.1);
  const mupf::MismatchCorrection c(tac, vis);
  ASSERT_TRUE(c.known());
  // An object point as touch sees it must land where vision sees it: T_vis T_tac⁻¹ p.
  const geometry::Vector3 obj(0.05, -0.02, 0.01);
  const geometry::Vector3 raw = tac.transform(obj);
  const auto out = c.correct({raw}, tac);
  EXPECT_LT((out[0] - vis.transform(obj)).norm(), 1e-12);
  // After the object moved by D (both estimates move with it), the correction follows.
  const geometry::Pose d = geometry::Pose::from_euler_zyx({0.02, -0.01, 0.0}, 0.4, 0.0, 0.0);
  const auto moved = c.correct({(d * tac).transform(obj)}, d * tac);
  EXPECT_LT((moved[0] - (d * vis).transform(obj)).norm(), 1e-12);
  const mupf::MismatchCorrection none;
  EXPECT_EQ(none.correct({raw}, tac)[0], raw);
}

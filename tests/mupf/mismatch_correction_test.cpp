// The visuo-tactile correction uses the full rigid transform, and each error model (moving with
// the hand / fixed in the root frame) is exact for its own kind of error and off by the analytic
// 2·sin(θ/2)·|d| for the other after a push d.
#include "vtloc/mupf/mismatch_correction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vtloc/mupf/motion_model.h"

using namespace vtloc;

TEST(MismatchCorrection, MapsTactileFrameOntoVisualFrame) {
  const geometry::Pose vis = geometry::Pose::from_euler_zyx({0.40, 0.05, 0.10}, 0.3, 0.1, -0.2);
  const geometry::Pose tac = geometry::Pose::from_euler_zyx({0.43, 0.02, 0.12}, 0.2, 0.15, -0.1);
  for (auto frame : {mupf::MismatchFrame::hand, mupf::MismatchFrame::root}) {
    const mupf::MismatchCorrection c(tac, vis, frame);
    ASSERT_TRUE(c.known());
    // An object point as touch sees it must land where vision sees it: T_vis T_tac⁻¹ p.
    const geometry::Vector3 obj(0.05, -0.02, 0.01);
    const geometry::Vector3 raw = tac.transform(obj);
    EXPECT_LT((c.correct({raw}, tac)[0] - vis.transform(obj)).norm(), 1e-12);
    EXPECT_LT((c.matched().transform(raw) - vis.transform(obj)).norm(), 1e-12);
  }
  const mupf::MismatchCorrection none;
  const geometry::Vector3 p(0.4, 0.0, 0.1);
  EXPECT_EQ(none.correct({p}, vis)[0], p);
}

namespace {

// The thesis-like scene: the object seen by vision at T_vis, a 5° mismatch about the vertical
// through the wrist, and a push of `push` m along the root x axis (object and hand move by D).
struct Scene {
  geometry::Pose vis = geometry::Pose::from_euler_zyx({0.40, 0.00, 0.10}, 2.17, 0.0, 0.0);
  geometry::Vector3 wrist{0.30, 0.05, 0.12};
  double angle = 5.0 * std::numbers::pi / 180.0;
  geometry::Pose error() const {  // the mismatch at matching time: raw = E · true
    return mupf::rigid_motion(geometry::Vector3::Zero(), {0, 0, angle}, wrist);
  }
};

/// Distance between the corrected raw contacts and where vision would see them after the push.
double corrected_error(mupf::MismatchFrame model, bool error_moves_with_hand, double push) {
  const Scene s;
  const geometry::Pose e0 = s.error();
  const geometry::Pose d =
      mupf::rigid_motion({-push, 0.0, 0.0}, geometry::Vector3::Zero(), geometry::Vector3::Zero());
  // With the hand the error's pivot (the wrist) moves with the push: E_k = D E₀ D⁻¹.
  const geometry::Pose ek = error_moves_with_hand ? d * e0 * d.inverse() : e0;
  const geometry::Pose tac0 = e0 * s.vis;   // where touch places the object when matching
  const geometry::Pose truth = d * s.vis;   // the object after the push
  const geometry::Pose tac_k = ek * truth;  // where touch places it now (the aux estimate)
  const mupf::MismatchCorrection c(tac0, s.vis, model);
  double worst = 0.0;
  for (const geometry::Vector3& obj :
       {geometry::Vector3(0.12, 0.03, 0.0), geometry::Vector3(-0.05, 0.085, 0.02),
        geometry::Vector3(0.0, 0.0, 0.0275)}) {
    const geometry::Vector3 raw = ek.transform(truth.transform(obj));
    worst = std::max(worst, (c.correct({raw}, tac_k)[0] - truth.transform(obj)).norm());
  }
  return worst;
}

}  // namespace

TEST(MismatchCorrection, EachModelIsExactForItsKindOfError) {
  for (double push : {0.05, 0.10}) {
    EXPECT_LT(corrected_error(mupf::MismatchFrame::hand, true, push), 1e-12) << push;
    EXPECT_LT(corrected_error(mupf::MismatchFrame::root, false, push), 1e-12) << push;
  }
}

TEST(MismatchCorrection, TheWrongModelIsOffByTheMismatchTimesThePush) {
  const double angle = 5.0 * std::numbers::pi / 180.0;
  for (double push : {0.05, 0.10}) {
    // The wrong model moves the corrected points by the push turned by the mismatch instead of
    // by the push itself: |R d − d| = 2 sin(θ/2)|d| (4.36 mm after 5 cm, 8.72 mm after 10 cm).
    const double want = 2.0 * std::sin(angle / 2.0) * push;
    EXPECT_NEAR(corrected_error(mupf::MismatchFrame::root, true, push), want, 1e-9) << push;
    EXPECT_NEAR(corrected_error(mupf::MismatchFrame::hand, false, push), want, 1e-9) << push;
  }
  EXPECT_NEAR(2.0 * std::sin(angle / 2.0) * 0.05, 0.00436, 1e-5);
}

#include "core/orientation.h"

#include <gtest/gtest.h>

namespace silmocap {
namespace {

TEST(Orientation, YawBinsFollowTheDocumentedBounds) {
  EXPECT_EQ(OrientationFromYaw(0.0), BodyOrientation::kForwardRight);
  EXPECT_EQ(OrientationFromYaw(67.4), BodyOrientation::kForwardRight);
  EXPECT_EQ(OrientationFromYaw(67.5), BodyOrientation::kRight);
  EXPECT_EQ(OrientationFromYaw(90.0), BodyOrientation::kRight);
  EXPECT_EQ(OrientationFromYaw(112.5), BodyOrientation::kRight);
  EXPECT_EQ(OrientationFromYaw(112.6), BodyOrientation::kBackwardRight);
  EXPECT_EQ(OrientationFromYaw(180.0), BodyOrientation::kBackwardRight);
  EXPECT_EQ(OrientationFromYaw(-0.1), BodyOrientation::kForwardLeft);
  EXPECT_EQ(OrientationFromYaw(-67.4), BodyOrientation::kForwardLeft);
  EXPECT_EQ(OrientationFromYaw(-67.5), BodyOrientation::kLeft);
  EXPECT_EQ(OrientationFromYaw(-112.5), BodyOrientation::kLeft);
  EXPECT_EQ(OrientationFromYaw(-112.6), BodyOrientation::kBackwardLeft);
  EXPECT_EQ(OrientationFromYaw(-179.9), BodyOrientation::kBackwardLeft);
  // Any range wraps.
  EXPECT_EQ(OrientationFromYaw(360.0 + 90.0), BodyOrientation::kRight);
  EXPECT_EQ(OrientationFromYaw(-180.0), BodyOrientation::kBackwardRight);
}

TEST(Orientation, RangesContainTheirClassAndCoverTheCircle) {
  for (int i = 0; i < kNumOrientations; ++i) {
    const BodyOrientation o = static_cast<BodyOrientation>(i);
    double lo = 0, hi = 0;
    OrientationYawRange(o, &lo, &hi);
    EXPECT_LT(lo, hi);
    EXPECT_EQ(OrientationFromYaw(0.5 * (lo + hi)), o) << OrientationName(o);
  }
  // Every yaw falls into the range of its class.
  for (double y = -179.75; y <= 180.0; y += 0.5) {
    double lo = 0, hi = 0;
    OrientationYawRange(OrientationFromYaw(y), &lo, &hi);
    EXPECT_GE(y, lo);
    EXPECT_LE(y, hi);
  }
}

TEST(Orientation, NamesRoundTripAndBadNamesErr) {
  for (int i = 0; i < kNumOrientations; ++i) {
    const BodyOrientation o = static_cast<BodyOrientation>(i);
    EXPECT_EQ(ParseOrientation(OrientationName(o)).value(), o);
  }
  EXPECT_EQ(OrientationName(BodyOrientation::kBackwardLeft), "backward-left");
  const StatusOr<BodyOrientation> bad = ParseOrientation("sideways");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("'sideways'"), std::string::npos);
}

TEST(Orientation, FacesCameraAndWrap) {
  EXPECT_TRUE(FacesCamera(BodyOrientation::kForwardLeft));
  EXPECT_TRUE(FacesCamera(BodyOrientation::kForwardRight));
  EXPECT_FALSE(FacesCamera(BodyOrientation::kBackwardRight));
  EXPECT_FALSE(FacesCamera(BodyOrientation::kLeft));
  EXPECT_DOUBLE_EQ(WrapDeg180(190.0), -170.0);
  EXPECT_DOUBLE_EQ(WrapDeg180(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(WrapDeg180(540.0), 180.0);
  EXPECT_DOUBLE_EQ(WrapDeg180(-30.0), -30.0);
}

}  // namespace
}  // namespace silmocap

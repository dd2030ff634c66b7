// The paper's 2D pose extraction (Sec. 3.3, Algorithms 1-6): fit the 10-cylinder model to a
// binary silhouette.
#pragma once

#include "core/body_model.h"
#include "core/image.h"
#include "core/pose2d.h"
#include "core/status.h"

namespace silmocap {

struct Fit2dOptions {
  // The silhouette is cropped to its bounding box and scaled to this height (pixels) before
  // fitting (Sec. 4: "we normalize the silhouette to a fixed size"). Range [50, 2000].
  int normalized_height_px = 200;
  // Algorithm 1: numberOfDivision (>= 2) and minimumStepAngle (degrees, > 0).
  int angle_divisions = 8;
  double min_step_angle_deg = 1.0;
  // Algorithm 6: numberOfDivision (>= 2); minimumStepRatio, 0 = the paper's 1 / length (length
  // of the segment in normalised pixels).
  int foreshortening_divisions = 5;
  double min_step_ratio = 0.0;
  // Algorithm 4: minimumCornerDistance (scan-line points, >= 1) and
  // minimumCornerAngleDifference (degrees, >= 0).
  int min_corner_distance = 4;
  double min_corner_angle_diff_deg = 10.0;
  // Table 1(c) limits for Algorithm 1.
  JointLimits limits;
  // Model assumption for the torso's cross-section (see BodyDimensions::torso_depth_ratio), used
  // to turn the measured torso width ratio into shoulder/hip spacing.
  double torso_depth_ratio = 0.5;
  Status Validate() const;
};

// Fits the model to `mask` (0 = background, non-zero = performer; image size). The result is in
// image coordinates, image-sided (see core/pose2d.h). Errors: an empty mask (kFailedPrecondition:
// "no performer"), invalid options.
StatusOr<Pose2d> FitPose2d(const ImageGray8& mask, const Fit2dOptions& options);

}  // namespace silmocap

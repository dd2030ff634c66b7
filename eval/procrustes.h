// Similarity Procrustes alignment (Umeyama 1991): the rotation, uniform scale and translation
// that best map one 3D point set onto another in the least-squares sense. Used by PA-MPJPE
// (eval/metrics.h), which scores the shape of a pose regardless of where the scaled
// orthographic lift (paper Sec. 3.4.1) put it, how large it made it, or how it is turned.
#pragma once

#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/status.h"

namespace silmocap {

struct ProcrustesOptions {
  // When false (the default, "reflection guard"), the rotation is forced to det(R) = +1, so a
  // mirrored pose (e.g. left/right swapped in depth) is not explained away by a reflection.
  bool allow_reflection = false;
  // Estimate the scale (similarity). When false the scale is fixed at 1 (rigid alignment).
  bool with_scale = true;
  Status Validate() const { return Status::Ok(); }
};

// target ~= scale * rotation * source + translation.
struct SimilarityTransform {
  glm::dmat3 rotation{1.0};  // orthonormal; det = +1 unless allow_reflection chose a reflection
  double scale = 1.0;        // > 0
  glm::dvec3 translation{0.0};

  glm::dvec3 Apply(const glm::dvec3& p) const { return scale * (rotation * p) + translation; }
};

struct ProcrustesResult {
  SimilarityTransform transform;
  std::vector<glm::dvec3> aligned;  // transform applied to every source point
  double mean_error = 0.0;          // mean Euclidean distance aligned[i] -> target[i]
  double rms_error = 0.0;           // root mean square of the same distances
};

// Aligns `source` onto `target` (same size, >= 3 points, all coordinates finite). Errors: size
// mismatch, too few points, non-finite coordinates, or a source set collapsed to one point (no
// scale is defined). Degenerate (collinear/coplanar) sets are accepted: the rotation is then
// not unique, but the returned one still minimises the error.
StatusOr<ProcrustesResult> AlignProcrustes(const std::vector<glm::dvec3>& source,
                                           const std::vector<glm::dvec3>& target,
                                           const ProcrustesOptions& options = {});

}  // namespace silmocap

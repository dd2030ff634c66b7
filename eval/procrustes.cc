// Umeyama's closed form (S. Umeyama, "Least-squares estimation of transformation parameters
// between two point patterns", PAMI 1991, Eqs. 40-42): with centred sets X (source) and Y
// (target), the cross-covariance Sigma = Y X^T / n = U D V^T gives R = U S V^T, where
// S = diag(1, 1, sign) and sign = det(U) det(V) when reflections are forbidden, scale
// c = trace(D S) / var(X) and t = mean(Y) - c R mean(X).
#include "eval/procrustes.h"

#include <cmath>

#include <Eigen/Dense>

namespace silmocap {

StatusOr<ProcrustesResult> AlignProcrustes(const std::vector<glm::dvec3>& source,
                                           const std::vector<glm::dvec3>& target,
                                           const ProcrustesOptions& options) {
  SILMOCAP_RETURN_IF_ERROR(options.Validate());
  if (source.size() != target.size()) {
    return InvalidArgument("procrustes: source has {} points but target has {}: must be equal",
                           source.size(),
                           target.size());
  }
  const int n = static_cast<int>(source.size());
  if (n < 3) return InvalidArgument("procrustes: {} points: must be >= 3", n);
  Eigen::Matrix3Xd x(3, n);
  Eigen::Matrix3Xd y(3, n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(source[i][k]) || !std::isfinite(target[i][k])) {
        return InvalidArgument("procrustes: point {} has a non-finite coordinate", i);
      }
    }
    x.col(i) = Eigen::Vector3d(source[i].x, source[i].y, source[i].z);
    y.col(i) = Eigen::Vector3d(target[i].x, target[i].y, target[i].z);
  }
  const Eigen::Vector3d mean_x = x.rowwise().mean();
  const Eigen::Vector3d mean_y = y.rowwise().mean();
  const Eigen::Matrix3Xd xc = x.colwise() - mean_x;
  const Eigen::Matrix3Xd yc = y.colwise() - mean_y;
  const double var_x = xc.squaredNorm() / n;
  if (!(var_x > 1e-24)) {
    return InvalidArgument("procrustes: all source points coincide: scale is undefined");
  }
  const Eigen::Matrix3d sigma = yc * xc.transpose() / n;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d s_diag(1.0, 1.0, 1.0);
  if (!options.allow_reflection &&
      svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) {
    // The reflection guard: flip the axis of the smallest singular value so det(R) = +1.
    s_diag(2) = -1.0;
  }
  const Eigen::Matrix3d r = svd.matrixU() * s_diag.asDiagonal() * svd.matrixV().transpose();
  double scale = 1.0;
  if (options.with_scale) {
    scale = svd.singularValues().dot(s_diag) / var_x;
    // A negative trace only happens for pathological inputs under the guard; a similarity needs
    // a positive scale, and the best positive one is then tiny, so keep it strictly positive.
    if (!(scale > 0.0)) scale = 1e-12;
  }
  const Eigen::Vector3d t = mean_y - scale * r * mean_x;

  ProcrustesResult result;
  for (int c = 0; c < 3; ++c) {
    for (int rr = 0; rr < 3; ++rr)
      result.transform.rotation[c][rr] = r(rr, c);  // glm: column-major
  }
  result.transform.scale = scale;
  result.transform.translation = glm::dvec3(t(0), t(1), t(2));
  result.aligned.resize(n);
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    result.aligned[i] = result.transform.Apply(source[i]);
    const glm::dvec3 d = result.aligned[i] - target[i];
    const double dist_sq = d.x * d.x + d.y * d.y + d.z * d.z;
    sum += std::sqrt(dist_sq);
    sum_sq += dist_sq;
  }
  result.mean_error = sum / n;
  result.rms_error = std::sqrt(sum_sq / n);
  return result;
}

}  // namespace silmocap

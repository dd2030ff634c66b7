#include "solver/silhouette.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace silmocap {
namespace {

constexpr double kMaxColourDistance =
    442.0;  // sqrt(3) * 255 = 441.7, rounded up
constexpr int kMaxMorphRadiusPx = 50;

// Sets the pixels of `mask` (0/255) that belong to background regions not
// connected to the image border: the holes of the silhouette (e.g. where the
// performer's colour matches the background). Flood fill from a one-pixel frame
// around the image reaches everything outside.
void FillHoles(cv::Mat* mask) {
  cv::Mat padded;
  cv::copyMakeBorder(
      *mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128));
  cv::Mat holes;
  cv::compare(
      padded(cv::Rect(1, 1, mask->cols, mask->rows)), 0, holes, cv::CMP_EQ);
  cv::bitwise_or(*mask, holes, *mask);
}

}  // namespace

Status SilhouetteOptions::Validate() const {
  if (!(threshold >= 0.0 && threshold <= kMaxColourDistance)) {
    return InvalidArgument("silhouette.threshold = {}: must be in [0, 442]",
                           threshold);
  }
  if (morph_radius_px < 0 || morph_radius_px > kMaxMorphRadiusPx) {
    return InvalidArgument(
        "silhouette.morph_radius_px = {}: must be in [0, {}]",
        morph_radius_px,
        kMaxMorphRadiusPx);
  }
  if (!(min_area_fraction >= 0.0 && min_area_fraction <= 1.0)) {
    return InvalidArgument(
        "silhouette.min_area_fraction = {}: must be in [0, 1]",
        min_area_fraction);
  }
  return Status::Ok();
}

StatusOr<SilhouetteResult> SilhouetteExtractor::Extract(
    const ImageGray8& foreground) {
  SILMOCAP_RETURN_IF_ERROR(options_.Validate());
  if (foreground.empty() ||
      foreground.pixels.size() !=
          static_cast<size_t>(foreground.width) * foreground.height) {
    return InvalidArgument(
        "silhouette: foreground mask {}x{} is empty or its buffer has {} bytes",
        foreground.width,
        foreground.height,
        foreground.pixels.size());
  }
  const int width = foreground.width, height = foreground.height;
  SilhouetteResult result;
  result.mask = ImageGray8(width, height);
  try {
    const cv::Mat raw(
        height, width, CV_8UC1, const_cast<uint8_t*>(foreground.pixels.data()));
    cv::Mat binary;
    cv::compare(raw, 0, binary, cv::CMP_GT);
    if (options_.morph_radius_px > 0) {
      // Opening removes isolated noise pixels, closing bridges small gaps
      // (Sec. 3.2 only says the thresholded difference is the silhouette; the
      // clean-up is ours).
      const int size = 2 * options_.morph_radius_px + 1;
      const cv::Mat kernel =
          cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size));
      cv::morphologyEx(binary, binary, cv::MORPH_OPEN, kernel);
      cv::morphologyEx(binary, binary, cv::MORPH_CLOSE, kernel);
    }
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(
        binary, labels, stats, centroids, 8, CV_32S);
    const double min_area =
        std::max(1.0,
                 std::ceil(options_.min_area_fraction *
                           static_cast<double>(width) * height));
    int best = -1;
    double best_score = -std::numeric_limits<double>::infinity();
    for (int k = 1; k < count; ++k) {  // label 0 is the background
      const int area = stats.at<int>(k, cv::CC_STAT_AREA);
      if (area < min_area) continue;
      double score = area;
      if (options_.track_previous && has_previous_) {
        const double dx = centroids.at<double>(k, 0) - previous_cx_;
        const double dy = centroids.at<double>(k, 1) - previous_cy_;
        score = -(dx * dx + dy * dy);
      }
      // Strictly greater: ties keep the lower label, so the choice is
      // deterministic.
      if (score > best_score) {
        best_score = score;
        best = k;
      }
    }
    if (best < 0)
      return result;  // no performer in this frame: not an error (issue 3, part
                      // 1)

    cv::Mat mask(height, width, CV_8UC1, result.mask.pixels.data());
    cv::compare(labels, best, mask, cv::CMP_EQ);
    if (options_.fill_holes) FillHoles(&mask);
    result.performer_found = true;
    result.area_px = cv::countNonZero(mask);
    result.box.x = stats.at<int>(best, cv::CC_STAT_LEFT);
    result.box.y = stats.at<int>(best, cv::CC_STAT_TOP);
    result.box.width = stats.at<int>(best, cv::CC_STAT_WIDTH);
    result.box.height = stats.at<int>(best, cv::CC_STAT_HEIGHT);
    result.centroid_x = centroids.at<double>(best, 0);
    result.centroid_y = centroids.at<double>(best, 1);
  } catch (const cv::Exception& e) {
    return Internal("silhouette: OpenCV failed: {}", e.what());
  }
  has_previous_ = true;
  previous_cx_ = result.centroid_x;
  previous_cy_ = result.centroid_y;
  return result;
}

}  // namespace silmocap

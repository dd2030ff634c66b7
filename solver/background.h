// Background estimation (Sec. 3.2): the paper's Collins et al. (VSAM) style estimator, a temporal
// median, and OpenCV's MOG2 and KNN for comparison.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "core/image.h"
#include "core/status.h"

namespace silmocap {

enum class BackgroundMethod { kCollins, kMedian, kMog2, kKnn };
std::string_view BackgroundMethodName(BackgroundMethod m);  // "collins" | "median" | "mog2" | "knn"
StatusOr<BackgroundMethod> ParseBackgroundMethod(std::string_view name);

struct BackgroundOptions {
  BackgroundMethod method = BackgroundMethod::kCollins;
  // Frames read before the first silhouette to build the initial background (>= 3).
  int warmup_frames = 30;
  // Collins: adaptation rate alpha in (0, 1] for pixels where no motion is seen.
  double adaptation_rate = 0.05;
  // Collins: three-frame differencing threshold (colour distance, 0..441).
  double motion_threshold = 15.0;
  Status Validate() const;
};

class BackgroundModel {
 public:
  virtual ~BackgroundModel() = default;
  static StatusOr<std::unique_ptr<BackgroundModel>> Create(const BackgroundOptions& options);
  // Feeds a warm-up frame (before any Apply).
  virtual Status Learn(const ImageRgb8& frame) = 0;
  // Foreground mask (0/255) for `frame` and model update. For Collins/median the mask is
  // |frame - background| > threshold (colour distance); MOG2/KNN use their own test.
  virtual StatusOr<ImageGray8> Apply(const ImageRgb8& frame, double threshold) = 0;
  // The current background estimate (RGB).
  virtual ImageRgb8 Background() const = 0;
};

}  // namespace silmocap

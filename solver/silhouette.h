// Silhouette extraction (Sec. 3.2): threshold the difference to the background, clean up, keep
// the performer's connected component.
#pragma once

#include "core/image.h"
#include "core/status.h"

namespace silmocap {

struct SilhouetteOptions {
  // Colour distance |frame - background| (Euclidean over RGB, 0..441) above which a pixel is
  // foreground.
  double threshold = 30.0;
  // Morphological opening then closing radius (pixels, >= 0).
  int morph_radius_px = 1;
  bool fill_holes = true;
  // Components smaller than this fraction of the image are not a performer (0..1).
  double min_area_fraction = 0.002;
  // Keep the component nearest the previous frame's (else the largest).
  bool track_previous = true;
  Status Validate() const;
};

struct BoundingBox {
  int x = 0, y = 0, width = 0, height = 0;
};

struct SilhouetteResult {
  bool performer_found = false;
  ImageGray8 mask;  // 0/255, image size; all 0 without a performer
  BoundingBox box;
  int area_px = 0;
};

// Stateful only for track_previous.
class SilhouetteExtractor {
 public:
  explicit SilhouetteExtractor(const SilhouetteOptions& options) : options_(options) {}
  // `foreground` is the raw foreground mask from BackgroundModel::Apply.
  StatusOr<SilhouetteResult> Extract(const ImageGray8& foreground);

 private:
  SilhouetteOptions options_;
  bool has_previous_ = false;
  double previous_cx_ = 0.0, previous_cy_ = 0.0;
};

}  // namespace silmocap

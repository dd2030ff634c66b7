// Part evidence (issue 21, beyond the paper): a small fully convolutional network, trained on the
// renderer's own ground truth (scripts/train_parts), reads the performer's crop and says which
// body part each pixel shows and where each joint is. It sees what the silhouette cannot: an arm
// in front of the torso, which side is which, the front of the body from its back.
//
// The model is an ONNX file run by OpenCV's DNN module on the CPU, with a description beside it
// (`<stem>.json`: the crop it was trained on, its part and joint order; written by
// scripts/train_parts). Its output is 11 part logits (background, then the 10 segments of
// core/body_model.h) and 15 joint heatmaps (core/body_model.h Joint order) on a grid of
// `map_size` x `map_size` cells over the crop. A model may have a second output, 6 logits of the
// body's orientation class (core/orientation.h), which tell the front from the back.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "core/body_model.h"
#include "core/image.h"
#include "core/orientation.h"
#include "core/status.h"
#include "solver/evidence/part_crop.h"

namespace silmocap {

template <typename T>
class OptionTable;

// Part labels of the maps: 0 = background, 1..10 = Segment index + 1 (as the renderer's parts/).
inline constexpr int kNumPartLabels = kNumSegments + 1;

struct PartEvidenceOptions {
  // The ONNX model (its description `<stem>.json` beside it), or "none": no part evidence. A
  // relative path that does not exist from the working directory is read from the repository
  // root (as configs' data/ paths). The default is the committed model
  // (data/models/parts/MODEL.md): on since it improved the test suite (docs/decisions.md,
  // 2026-12-24); the paper's preset does not use it.
  std::string model = "data/models/parts/parts.onnx";
  bool enabled() const { return model != "none"; }
  // Checks every field against PartEvidenceOptionsTable().
  Status Validate() const;
};
// The key `solver.sequence.part_evidence` (core/option_table.h: a table with the prefix
// "solver.sequence", for SequenceOptions' table to Nest).
const OptionTable<PartEvidenceOptions>& PartEvidenceOptionsTable();

// A heatmap's maximum: where the network puts a joint, and how sure it is.
struct JointPeak {
  glm::dvec2 image_xy{0.0};  // image pixels (centres at +0.5), sub-cell (quadratic fit)
  double confidence = 0.0;   // the heatmap's value there: ~1 for a clear joint, ~0 for none
};

// The evidence of one frame, on the network's grid over the crop, with the crop's transform to
// the image. Cell (i, j) covers crop pixels [i, i + 1) * stride x [j, j + 1) * stride.
struct PartEvidence {
  PartCrop crop;
  int map_size = 0;  // cells a side; the stride is crop.size_px / map_size crop pixels
  // kNumPartLabels x map_size x map_size (label-major, then rows): softmax over labels per cell.
  std::vector<float> part_probabilities;
  // kNumJoints x map_size x map_size: the heatmaps (a Gaussian bump of height ~1 at a joint).
  std::vector<float> joint_heatmaps;
  std::array<JointPeak, kNumJoints> peaks{};
  // The probability of each body orientation class (core/orientation.h's order), from the
  // model's second head; empty for a model without one (PartEvidenceModel::has_orientation).
  std::optional<std::array<double, kNumOrientations>> orientation;

  // The probability that image point `image_xy` shows `label` (0..10), bilinear between cell
  // centres; outside the crop the background has probability 1.
  double PartProbability(int label, const glm::dvec2& image_xy) const;
  // Joint `joint`'s heatmap at `image_xy`, bilinear; 0 outside the crop.
  double JointHeat(Joint joint, const glm::dvec2& image_xy) const;
  // The most probable label of every pixel of a width x height image (0 outside the crop), e.g.
  // to compare with the renderer's parts/ or to draw; a few milliseconds at 640x480.
  ImageGray8 PartLabels(int width, int height) const;
};

class PartEvidenceModel {
 public:
  // Reads the model and its description and checks that they match: a forward pass on a blank
  // crop must give 1 x (11 + 15) x map_size x map_size. Errors name the file: missing model or
  // description, a file OpenCV cannot read, a description whose parts, joints or input channels
  // differ from this program's, an output of another shape. `model_path` "none" is an error
  // (there is nothing to load; callers check PartEvidenceOptions::enabled()). A relative path
  // missing from the working directory is read from the repository root (ResolvePartModelPath).
  static StatusOr<PartEvidenceModel> Load(const std::string& model_path);

  PartEvidenceModel(PartEvidenceModel&&) noexcept;
  PartEvidenceModel& operator=(PartEvidenceModel&&) noexcept;
  ~PartEvidenceModel();

  const std::string& path() const;
  int input_size_px() const;     // the crop's side in crop pixels
  double crop_margin() const;    // CropAroundBox's margin the model was trained with
  bool uses_silhouette() const;  // input RGB + the solver's silhouette (else RGB only)
  bool has_orientation() const;  // a second output: the orientation class (PartEvidence)
  int map_size() const;

  // The evidence of one frame: the crop around the solver's silhouette `box`, then the network.
  // `silhouette` (0/255, the image's size) is required when uses_silhouette() and ignored
  // otherwise. Errors: an empty box or image, a missing or mis-sized silhouette, OpenCV failing.
  // Not thread-safe (one model per thread); the same input gives the same bytes.
  StatusOr<PartEvidence> Run(const ImageRgb8& image,
                             const PixelBox& box,
                             const ImageGray8* silhouette);
  // The network on a crop already cut (CropPixels' layout, input_size_px() a side, 3 or 4
  // channels as uses_silhouette()).
  StatusOr<PartEvidence> RunOnCrop(const PartCrop& crop, const std::vector<uint8_t>& pixels);

 private:
  struct Impl;
  explicit PartEvidenceModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// `model_path` as given when it exists, or relative to the repository root when it is relative and
// does not (the path Load reads).
std::string ResolvePartModelPath(const std::string& model_path);

// The description file of a model: "<dir>/<stem>.json" for "<dir>/<stem>.onnx".
std::string PartEvidenceDescriptionPath(const std::string& model_path);

}  // namespace silmocap

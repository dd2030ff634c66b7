// Reading back what a render writes (synth/render_sequence.h): DIR/sequence.json (the camera, the
// body, the rate and the source clip) and the layout of the folder. The writer is
// synth/render_clip.cc; this is its reader, so that no caller parses the file ad hoc.
#pragma once

#include <string>

#include "core/body_model.h"
#include "core/camera.h"
#include "core/status.h"

namespace silmocap {

struct RenderedSequence {
  std::string dir;   // the render folder
  int frames = 0;    // frames rendered
  double fps = 0.0;  // rate of the rendered frames (after resampling and step), > 0
  // The camera as rendered (type, size, principal point, scale or focal length, pose).
  Camera camera;
  double azimuth_deg = 0.0;
  // The body drawn (Table 1, perhaps perturbed): what the metrics measure against.
  BodyDimensions body;
  double body_perturb = 0.0;
  uint64_t seed = 0;
  std::string source_path;       // the BVH clip
  std::string source_joint_map;  // the joint map used
  double source_fps = 0.0;
  int source_frames = 0;

  std::string FramesDir() const;           // DIR/frames
  std::string MaskPath(int frame) const;   // DIR/masks/NNNNNN.png
  std::string PartsPath(int frame) const;  // DIR/parts/NNNNNN.png
  std::string TruthPath() const;           // DIR/truth.jsonl
};

// Reads DIR/sequence.json. Errors name the file and the key that is missing or malformed
// ("render/sequence.json: camera.width_px: expected an integer").
StatusOr<RenderedSequence> ReadRenderedSequence(const std::string& dir);

}  // namespace silmocap

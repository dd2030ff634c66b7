// Streaming frame input for `silmocap solve`: a video file (OpenCV
// VideoCapture) or a folder of images (sorted by file name, e.g. a render's
// frames/). Frames are read one at a time, so memory does not grow with video
// length.
#pragma once

#include <memory>
#include <string>

#include "core/image.h"
#include "core/status.h"

namespace silmocap {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Opens a video file or a folder of frames. Errors: missing path, unreadable
  // video, a video from which not a single frame decodes (checked by reading,
  // not from the container header), a folder without images (png/jpg/jpeg/bmp,
  // case-insensitive).
  static StatusOr<std::unique_ptr<FrameSource>> Open(const std::string& path);
  // Reads the next frame into `frame` (RGB). Returns false at the end. Errors
  // name the file and frame: a corrupt image, or a frame whose size differs
  // from the first frame's.
  virtual StatusOr<bool> Next(ImageRgb8* frame) = 0;
  // Starts again from the first frame (the background estimator reads a warm-up
  // prefix first). A video is reopened.
  virtual Status Rewind() = 0;
  // Index of the frame the next call to Next() returns.
  virtual int position() const = 0;
  virtual std::string description() const = 0;
};

// Number of frames of `source`, counted by reading every frame (container
// headers are not trusted), then rewinds. Errors are those of Next() and
// Rewind().
StatusOr<int> CountFrames(FrameSource& source);

}  // namespace silmocap

// libFuzzer target: the BVH reader (core/bvh.h) on arbitrary text. Any input must give a clip or
// a Status, never a crash, a hang or an allocation beyond the declared limits.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const silmocap::StatusOr<silmocap::BvhClip> clip = silmocap::ParseBvh(text, "fuzz.bvh");
  if (clip.ok() && clip->num_frames > 0) {
    // Touch what a caller touches: every frame's local pose.
    for (int f = 0; f < clip->num_frames; ++f) (void)silmocap::BvhLocalPoseAt(*clip, f);
  }
  return 0;
}

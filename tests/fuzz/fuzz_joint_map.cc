// libFuzzer target: a joint-map file (synth/joint_map.h) as YAML text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "synth/joint_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)silmocap::ParseJointMap(text, "fuzz_map.yaml");
  return 0;
}

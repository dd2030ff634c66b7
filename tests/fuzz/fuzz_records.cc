// libFuzzer target: one line of truth.jsonl and of poses.jsonl (core/frame_records.h), each
// parsed as both record types.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/frame_records.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  (void)silmocap::ParseFrameTruth(line, "truth.jsonl:1");
  (void)silmocap::ParseSolvedFrame(line, "poses.jsonl:1");
  return 0;
}

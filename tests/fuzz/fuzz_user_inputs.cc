// libFuzzer target: a user inputs file (core/user_inputs.h), then its YAML round trip.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/user_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const silmocap::StatusOr<silmocap::UserInputs> inputs =
      silmocap::UserInputs::FromYamlString(text, "fuzz_inputs.yaml");
  if (inputs.ok()) {
    // What the writer emits must read back.
    const std::string again = inputs->ToYamlString();
    if (!silmocap::UserInputs::FromYamlString(again, "roundtrip.yaml").ok()) __builtin_trap();
  }
  return 0;
}

#include "synth/library_versions.h"

#include <embree3/rtcore_config.h>

namespace silmocap {

LibraryVersionList SynthLibraryVersions() { return {{"embree", RTC_VERSION_STRING}}; }

}  // namespace silmocap

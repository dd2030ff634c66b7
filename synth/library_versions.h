// The third-party libraries synth was compiled against (see core/library_versions.h).
#pragma once

#include "core/library_versions.h"

namespace silmocap {

// Embree.
LibraryVersionList SynthLibraryVersions();

}  // namespace silmocap

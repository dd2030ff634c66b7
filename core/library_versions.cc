#include "core/library_versions.h"

#include <OpenImageIO/oiioversion.h>
#include <fmt/core.h>

// yaml-cpp 0.7 has no version macro; core/CMakeLists.txt passes the CMake package version.
#ifndef SILMOCAP_YAML_CPP_VERSION
#define SILMOCAP_YAML_CPP_VERSION "unknown"
#endif

namespace silmocap {

LibraryVersionList CoreLibraryVersions() {
  return {
      {"openimageio", OIIO_VERSION_STRING},
      {"yaml_cpp", SILMOCAP_YAML_CPP_VERSION},
      {"fmt",
       fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100)},
      {"compiler", fmt::format("gcc {}", __VERSION__)},
  };
}

}  // namespace silmocap

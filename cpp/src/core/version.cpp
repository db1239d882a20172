#include "legato/core/version.hpp"

namespace legato {

// LEGATO_VERSION comes from CMake's project(VERSION), the package's one version number.
const char* version() { return LEGATO_VERSION; }

}  // namespace legato

// The library's version: the one number CMakeLists.txt's project() states (the Python package
// reads the same).
#pragma once

namespace legato {

/// "MAJOR.MINOR.PATCH".
const char* version();

}  // namespace legato

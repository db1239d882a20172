// Key function anchors for the error classes (their vtables live here).
#include "legato/core/errors.hpp"

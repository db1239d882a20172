# qpOASES's CMake config (cmeel-qpoases) sets qpOASES_INCLUDE_DIR and qpOASES_LIBRARY, not a
# target. legato::qpoases wraps them, so that the exported legato::legato_core names a target
# that each consumer resolves on its own machine (never a path of the build environment).
if(qpOASES_FOUND AND NOT TARGET legato::qpoases)
  add_library(legato::qpoases UNKNOWN IMPORTED)
  set_target_properties(legato::qpoases PROPERTIES
    IMPORTED_LOCATION "${qpOASES_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${qpOASES_INCLUDE_DIR}")
endif()

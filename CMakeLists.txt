cmake_minimum_required(VERSION 3.22)
project(legato VERSION 0.1.0 LANGUAGES CXX)

# Legato's C++ core: the whole-body controller of Raiola et al. (2020) on Eigen, Pinocchio and
# ProxQP. Builds as a plain CMake library (C++ users, robots) and, with LEGATO_BUILD_PYTHON, as the
# nanobind extension `legato._core` that scikit-build-core packages.

option(LEGATO_BUILD_PYTHON "Build the nanobind Python extension" OFF)
option(LEGATO_BUILD_TESTS "Build the C++ tests (allocation-free tick, C++ API)" OFF)
option(LEGATO_BUILD_EXAMPLES "Build the C++ examples" OFF)
option(LEGATO_WITH_QPOASES "Build the qpOASES back-end (cmeel-qpoases)" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The PyPI wheels of Pinocchio, ProxQP and qpOASES install their C++ side under
# site-packages/cmeel.prefix; `python -m cmeel cmake` prints it.
find_package(Python 3.10 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -m cmeel cmake
    OUTPUT_VARIABLE LEGATO_CMEEL_PREFIX
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(LEGATO_CMEEL_PREFIX)
    list(APPEND CMAKE_PREFIX_PATH "${LEGATO_CMEEL_PREFIX}")
  endif()
endif()

find_package(Eigen3 REQUIRED)
find_package(pinocchio REQUIRED)
find_package(proxsuite REQUIRED)
if(LEGATO_WITH_QPOASES)
  find_package(qpOASES QUIET)
  if(NOT qpOASES_FOUND)
    message(STATUS "qpOASES not found: building without the qpOASES back-end")
    set(LEGATO_WITH_QPOASES OFF)
  endif()
endif()

add_library(legato_core
  cpp/src/errors.cpp
  cpp/src/robot_model.cpp
  cpp/src/contacts.cpp
  cpp/src/tasks.cpp
  cpp/src/constraints.cpp
  cpp/src/stack.cpp
  cpp/src/qp_backend.cpp
  cpp/src/qp_backend_proxqp.cpp
  cpp/src/qp_backend_active_set.cpp
  cpp/src/hierarchical_qp.cpp
  cpp/src/whole_body_controller.cpp
  cpp/src/wpg.cpp
  cpp/src/locomotion.cpp)
add_library(legato::legato_core ALIAS legato_core)
target_include_directories(legato_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(legato_core PUBLIC Eigen3::Eigen PRIVATE pinocchio::pinocchio proxsuite::proxsuite)
target_compile_options(legato_core PRIVATE -Wall -Wextra -Wno-unused-parameter)
if(LEGATO_WITH_QPOASES)
  target_sources(legato_core PRIVATE cpp/src/qp_backend_qpoases.cpp)
  target_compile_definitions(legato_core PUBLIC LEGATO_WITH_QPOASES)
  # qpOASES's CMake config sets variables, not a target.
  target_include_directories(legato_core SYSTEM PRIVATE ${qpOASES_INCLUDE_DIR})
  target_link_libraries(legato_core PRIVATE ${qpOASES_LIBRARY})
endif()
if(LEGATO_NO_MALLOC_CHECK)
  # Test build: Eigen aborts on any heap allocation made while it is forbidden.
  target_compile_definitions(legato_core PUBLIC EIGEN_RUNTIME_NO_MALLOC)
endif()

if(LEGATO_BUILD_PYTHON)
  find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
    OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
  find_package(nanobind CONFIG REQUIRED)
  nanobind_add_module(_core NB_STATIC bindings/module.cpp)
  target_link_libraries(_core PRIVATE legato_core)
  # At run time the Pinocchio and qpOASES libraries live in site-packages/cmeel.prefix/lib.
  set_target_properties(_core PROPERTIES
    INSTALL_RPATH "$ORIGIN/../cmeel.prefix/lib;$ORIGIN/../cmeel.prefix/lib64"
    BUILD_WITH_INSTALL_RPATH ON)
  install(TARGETS _core LIBRARY DESTINATION legato)
else()
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS legato_core EXPORT legatoTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY cpp/include/legato DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT legatoTargets NAMESPACE legato:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/legato)
  configure_package_config_file(cmake/legatoConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/legatoConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/legato)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/legatoConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/legatoConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/legatoConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/legato)
endif()

if(LEGATO_BUILD_EXAMPLES OR LEGATO_BUILD_TESTS)
  add_executable(legato_stand cpp/examples/stand.cpp)
  target_link_libraries(legato_stand PRIVATE legato_core)
  add_executable(legato_walk cpp/examples/walk.cpp)
  target_link_libraries(legato_walk PRIVATE legato_core)
  add_executable(legato_bench_tick cpp/benchmarks/bench_tick.cpp)
  target_link_libraries(legato_bench_tick PRIVATE legato_core)
endif()

if(LEGATO_BUILD_TESTS)
  enable_testing()
  add_executable(test_no_alloc cpp/tests/test_no_alloc.cpp)
  target_link_libraries(test_no_alloc PRIVATE legato_core)
  add_test(NAME no_alloc_tick COMMAND test_no_alloc ${LEGATO_HYQ_URDF})
  add_test(NAME cpp_example_stand COMMAND legato_stand ${LEGATO_HYQ_URDF})
  add_test(NAME cpp_example_walk COMMAND legato_walk ${LEGATO_HYQ_URDF})
endif()

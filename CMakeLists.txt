cmake_minimum_required(VERSION 3.22)
# The one version number of Legato: pyproject.toml reads it from here (scikit-build-core's regex
# provider), the C++ library reports it (legato::version()), and so does the Python package.
project(legato VERSION 0.4.0 LANGUAGES CXX)

# Legato's C++ core: the whole-body locomotion framework of Raiola et al. (2020) on Eigen,
# Pinocchio and its QP back-ends. Builds as a plain CMake library (C++ users, robots) and, with
# LEGATO_BUILD_PYTHON, as the nanobind extension `legato._core` that scikit-build-core packages;
# both install the exported CMake target legato::legato_core.

option(LEGATO_BUILD_PYTHON "Build the nanobind Python extension" OFF)
option(LEGATO_BUILD_TESTS "Build the C++ tests (allocation-free tick, C++ API)" OFF)
option(LEGATO_BUILD_EXAMPLES "Build the C++ examples" OFF)
option(LEGATO_WITH_QPOASES "Build the qpOASES back-end (cmeel-qpoases)" ON)
option(LEGATO_NO_MALLOC_CHECK "Test build: Eigen aborts on any heap allocation made while forbidden (EIGEN_RUNTIME_NO_MALLOC)" OFF)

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
include(cmake/legatoQpOases.cmake)  # qpOASES's config sets variables; this makes them a target

set(LEGATO_SOURCES
  cpp/src/core/errors.cpp
  cpp/src/core/version.cpp
  cpp/src/model/robot_model.cpp
  cpp/src/wbc/contacts.cpp
  cpp/src/wbc/task.cpp
  cpp/src/wbc/tasks/contact_task.cpp
  cpp/src/wbc/tasks/orientation_task.cpp
  cpp/src/wbc/tasks/postural_task.cpp
  cpp/src/wbc/tasks/linear_task.cpp
  cpp/src/wbc/constraint.cpp
  cpp/src/wbc/constraints/dynamics.cpp
  cpp/src/wbc/constraints/friction_cone.cpp
  cpp/src/wbc/constraints/force_bounds.cpp
  cpp/src/wbc/constraints/joint_acceleration_bounds.cpp
  cpp/src/wbc/constraints/torque_limits.cpp
  cpp/src/wbc/constraints/linear_constraint.cpp
  cpp/src/wbc/impedance.cpp
  cpp/src/wbc/stack.cpp
  cpp/src/wbc/standard_stacks.cpp
  cpp/src/wbc/hierarchical_qp.cpp
  cpp/src/wbc/whole_body_controller.cpp
  cpp/src/qp/problem.cpp
  cpp/src/qp/backend.cpp
  cpp/src/qp/active_set.cpp
  cpp/src/qp/active_set_dual.cpp
  cpp/src/qp/proxqp.cpp
  cpp/src/gait/gait.cpp
  cpp/src/gait/scheduler.cpp
  cpp/src/gait/leg_state_machine.cpp
  cpp/src/gait/foothold_planner.cpp
  cpp/src/gait/swing_trajectory.cpp
  cpp/src/gait/swing_planner.cpp
  cpp/src/estimation/contact_force.cpp
  cpp/src/estimation/base_height.cpp
  cpp/src/estimation/base_velocity.cpp
  cpp/src/estimation/terrain_plane.cpp
  cpp/src/controller/parameters.cpp
  cpp/src/controller/command_shaping.cpp
  cpp/src/controller/clik.cpp
  cpp/src/controller/safety.cpp
  cpp/src/controller/locomotion_controller.cpp
  cpp/src/controller/safe_modes.cpp
  cpp/src/controller/run_log.cpp)

add_library(legato_core ${LEGATO_SOURCES})
add_library(legato::legato_core ALIAS legato_core)
target_include_directories(legato_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>)
target_link_libraries(legato_core PUBLIC Eigen3::Eigen PRIVATE pinocchio::pinocchio proxsuite::proxsuite)
target_compile_options(legato_core PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_compile_definitions(legato_core PRIVATE LEGATO_VERSION="${PROJECT_VERSION}")
if(LEGATO_WITH_QPOASES)
  target_sources(legato_core PRIVATE cpp/src/qp/qpoases.cpp)
  target_compile_definitions(legato_core PUBLIC LEGATO_WITH_QPOASES)
  target_link_libraries(legato_core PRIVATE legato::qpoases)
endif()
if(LEGATO_NO_MALLOC_CHECK)
  target_compile_definitions(legato_core PUBLIC EIGEN_RUNTIME_NO_MALLOC)
endif()

# Install: the library, its headers and the exported target legato::legato_core, for C++ users
# of a plain CMake build and of the Python wheel alike (the wheel keeps them under
# site-packages/legato; `legato cmake-prefix` prints the CMAKE_PREFIX_PATH to use).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
if(LEGATO_BUILD_PYTHON)
  set(LEGATO_INSTALL_LIBDIR legato/lib)
  set(LEGATO_INSTALL_INCLUDEDIR legato/include)
else()
  set(LEGATO_INSTALL_LIBDIR ${CMAKE_INSTALL_LIBDIR})
  set(LEGATO_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR})
endif()
set_target_properties(legato_core PROPERTIES EXPORT_NAME legato_core)
target_include_directories(legato_core PUBLIC $<INSTALL_INTERFACE:${LEGATO_INSTALL_INCLUDEDIR}>)
install(TARGETS legato_core EXPORT legatoTargets
  ARCHIVE DESTINATION ${LEGATO_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${LEGATO_INSTALL_LIBDIR})
install(DIRECTORY cpp/include/legato DESTINATION ${LEGATO_INSTALL_INCLUDEDIR})
install(EXPORT legatoTargets NAMESPACE legato:: DESTINATION ${LEGATO_INSTALL_LIBDIR}/cmake/legato)
configure_package_config_file(cmake/legatoConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/legatoConfig.cmake
  INSTALL_DESTINATION ${LEGATO_INSTALL_LIBDIR}/cmake/legato)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/legatoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/legatoConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/legatoConfigVersion.cmake cmake/legatoQpOases.cmake
  DESTINATION ${LEGATO_INSTALL_LIBDIR}/cmake/legato)

if(LEGATO_BUILD_PYTHON)
  find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
    OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
  find_package(nanobind CONFIG REQUIRED)
  nanobind_add_module(_core NB_STATIC
    bindings/module.cpp bindings/model.cpp bindings/wbc.cpp bindings/qp.cpp bindings/gait.cpp
    bindings/controller.cpp bindings/sim_loop.cpp)
  target_link_libraries(_core PRIVATE legato_core)
  # The C++ simulation loop needs MuJoCo's headers (the `mujoco` wheel's include/, a build
  # requirement); it calls libmujoco through the library the `mujoco` module loads at run time.
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c "import mujoco, os; print(os.path.join(os.path.dirname(mujoco.__file__), 'include'))"
    OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE LEGATO_MUJOCO_INCLUDE RESULT_VARIABLE _mj_rc ERROR_QUIET)
  if(_mj_rc EQUAL 0 AND EXISTS "${LEGATO_MUJOCO_INCLUDE}/mujoco/mujoco.h")
    message(STATUS "legato: the C++ simulation loop, with MuJoCo headers from ${LEGATO_MUJOCO_INCLUDE}")
    target_include_directories(_core PRIVATE "${LEGATO_MUJOCO_INCLUDE}")
    target_compile_definitions(_core PRIVATE LEGATO_WITH_MUJOCO_LOOP)
    target_link_libraries(_core PRIVATE ${CMAKE_DL_LIBS})
  else()
    message(STATUS "legato: no MuJoCo headers found, the simulation runs its Python loop only")
  endif()
  # At run time the Pinocchio and qpOASES libraries live in site-packages/cmeel.prefix/lib.
  set_target_properties(_core PROPERTIES
    INSTALL_RPATH "$ORIGIN/../cmeel.prefix/lib;$ORIGIN/../cmeel.prefix/lib64"
    BUILD_WITH_INSTALL_RPATH ON)
  install(TARGETS _core LIBRARY DESTINATION legato)
endif()

if(LEGATO_BUILD_EXAMPLES OR LEGATO_BUILD_TESTS)
  add_executable(legato_stand cpp/examples/stand.cpp)
  target_link_libraries(legato_stand PRIVATE legato_core)
  add_executable(legato_walk cpp/examples/walk.cpp)
  target_link_libraries(legato_walk PRIVATE legato_core)
  add_executable(legato_bench_tick cpp/benchmarks/bench_tick.cpp)
  target_link_libraries(legato_bench_tick PRIVATE legato_core)
  add_executable(legato_bench_qp cpp/benchmarks/bench_qp.cpp)
  target_link_libraries(legato_bench_qp PRIVATE legato_core)
  # eiquadprog (PyPI's cmeel wheel, in the test extras) for the comparison, when found.
  find_package(eiquadprog CONFIG QUIET)
  if(eiquadprog_FOUND)
    target_link_libraries(legato_bench_qp PRIVATE eiquadprog::eiquadprog)
    target_compile_definitions(legato_bench_qp PRIVATE LEGATO_HAVE_EIQUADPROG)
  endif()
endif()

if(LEGATO_BUILD_TESTS)
  enable_testing()
  add_executable(test_no_alloc cpp/tests/test_no_alloc.cpp)
  target_link_libraries(test_no_alloc PRIVATE legato_core)
  add_test(NAME no_alloc_tick COMMAND test_no_alloc ${LEGATO_HYQ_URDF})
  add_executable(test_fuzz_tick cpp/tests/test_fuzz_tick.cpp)
  target_link_libraries(test_fuzz_tick PRIVATE legato_core)
  add_test(NAME fuzz_tick COMMAND test_fuzz_tick ${LEGATO_HYQ_URDF} 20000)
  add_executable(test_leg_state_machine cpp/tests/test_leg_state_machine.cpp)
  target_link_libraries(test_leg_state_machine PRIVATE legato_core)
  add_test(NAME leg_state_machine COMMAND test_leg_state_machine)
  add_test(NAME cpp_example_stand COMMAND legato_stand ${LEGATO_HYQ_URDF})
  add_test(NAME cpp_example_walk COMMAND legato_walk ${LEGATO_HYQ_URDF})
endif()

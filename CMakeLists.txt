# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.25)
project(mcdpr VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MCDPR_BUILD_TESTS "Build the unit tests" ON)
option(MCDPR_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(MCDPR_BUILD_SIMULATION "Build the MuJoCo simulation (mcdpr::sim, mcdpr simulate)" ON)
option(MCDPR_BUILD_PLOTS "Build the figures (mcdpr::plot with PLplot; --no-plots otherwise)" ON)
option(MCDPR_BUILD_FUZZERS "Build the libFuzzer targets (clang only, fuzz/)" OFF)
option(MCDPR_BUILD_REPLAY "Build the 3D replay of report.html (three.js from Debian's libjs-three)" ON)
option(MCDPR_BUILD_PYTHON "Build the Python module and its tests (pybind11, pytest, numpy)" ON)
option(MCDPR_BUILD_BROWSER_TESTS "Run the replay's tests in chromium (needs the replay, the simulation, the plots)" ON)
option(MCDPR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MCDPR_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
if(MCDPR_SANITIZE_THREAD AND (MCDPR_SANITIZE OR MCDPR_BUILD_FUZZERS))
  message(FATAL_ERROR "ThreadSanitizer cannot be combined with AddressSanitizer")
endif()
if(MCDPR_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()

if(MCDPR_SANITIZE OR MCDPR_BUILD_FUZZERS)
  # The fuzzers' libraries are instrumented too, so that a bug inside them is reported.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MCDPR_BUILD_FUZZERS)
  # Coverage feedback from the libraries under test, not only from the fuzz target.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The Python module links the static libraries into a shared object: they are built as
# position-independent code. Not with the sanitizers: a sanitized module cannot load into Python.
if(MCDPR_BUILD_PYTHON AND (MCDPR_SANITIZE OR MCDPR_SANITIZE_THREAD OR MCDPR_BUILD_FUZZERS))
  message(FATAL_ERROR "A sanitized module cannot load into Python: configure the sanitizers and "
    "the fuzzers with -DMCDPR_BUILD_PYTHON=OFF")
endif()
if(MCDPR_BUILD_PYTHON)
  # Debian's interpreter, whose numpy and pytest are Debian's packages.
  if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(pybind11 2.10 CONFIG QUIET)
  if(pybind11_FOUND)
    message(STATUS "Python module: built for ${PYTHON_EXECUTABLE} (build/python)")
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(FATAL_ERROR "The Python module needs pybind11-dev (scripts/setup.sh installs it), or "
      "-DMCDPR_BUILD_PYTHON=OFF")
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# -Wrestrict: GCC 12 false positives inside std::string concatenation (GCC PR 105329).
set(MCDPR_WARNINGS -Wall -Wextra -Wpedantic -Wno-restrict)

# The modules and their layers (cmake/Layers.cmake, docs/architecture.md): each is one static
# library that links what its row of the table uses, so the targets point down as the includes
# do, and the configure step refuses an include that points up.
include(cmake/Layers.cmake)
mcdpr_check_layers(${CMAKE_CURRENT_SOURCE_DIR})
set(MCDPR_EXPORTED)
# mcdpr_module(<module> <target> SOURCES ...): the library mcdpr_<target> (mcdpr::<target>) of
# src/<module>, linking the targets of the modules it uses.
function(mcdpr_module module target)
  cmake_parse_arguments(M "" "" "SOURCES" ${ARGN})
  add_library(mcdpr_${target} ${M_SOURCES})
  add_library(mcdpr::${target} ALIAS mcdpr_${target})
  set_target_properties(mcdpr_${target} PROPERTIES EXPORT_NAME ${target})
  foreach(used IN LISTS MCDPR_USES_${module})
    get_property(used_target GLOBAL PROPERTY MCDPR_TARGET_OF_${used})
    if(TARGET ${used_target})
      target_link_libraries(mcdpr_${target} PUBLIC ${used_target})
    endif()
  endforeach()
  target_compile_options(mcdpr_${target} PRIVATE ${MCDPR_WARNINGS})
  set_property(GLOBAL PROPERTY MCDPR_TARGET_OF_${module} mcdpr_${target})
  set_property(GLOBAL APPEND PROPERTY MCDPR_EXPORTED mcdpr_${target})
endfunction()

# The header-only modules (common, autodiff): the include directory, Eigen and C++20 (the
# headers use std::span and concepts).
add_library(mcdpr_common INTERFACE)
add_library(mcdpr::common ALIAS mcdpr_common)
set_target_properties(mcdpr_common PROPERTIES EXPORT_NAME common)
target_include_directories(mcdpr_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mcdpr_common INTERFACE Eigen3::Eigen)
target_compile_features(mcdpr_common INTERFACE cxx_std_20)
set_property(GLOBAL PROPERTY MCDPR_TARGET_OF_common mcdpr_common)
set_property(GLOBAL PROPERTY MCDPR_TARGET_OF_autodiff mcdpr_common)
set_property(GLOBAL APPEND PROPERTY MCDPR_EXPORTED mcdpr_common)

# The core: no I/O, no global state, no solver.
mcdpr_module(model model SOURCES src/model/scenario.cpp src/model/geometry.cpp src/model/validation.cpp
  src/model/resample.cpp src/model/random_task.cpp)
mcdpr_module(wrench wrench SOURCES src/wrench/tipping.cpp src/wrench/available_wrench_set.cpp
  src/wrench/capacity_margin.cpp src/wrench/tension_distribution.cpp src/wrench/wrench_model.cpp
  src/wrench/workspace_map.cpp src/wrench/traction.cpp src/wrench/general_wrench.cpp)
mcdpr_module(nlp nlp SOURCES src/nlp/problem.cpp src/nlp/parallel.cpp src/nlp/solver.cpp)
target_link_libraries(mcdpr_nlp PRIVATE Threads::Threads)
mcdpr_module(kinematics kinematics SOURCES src/kinematics/drive_geometry.cpp)
mcdpr_module(planning planning SOURCES src/planning/keep_out_region.cpp
  src/planning/transcription.cpp src/planning/drive_transcription.cpp src/planning/plan.cpp
  src/planning/plan_check.cpp src/planning/grid_path.cpp src/planning/platform_path.cpp
  src/planning/initial_guess.cpp src/planning/greedy_planner.cpp src/planning/plan_metrics.cpp
  src/planning/transcription_planner.cpp src/planning/task_precheck.cpp
  src/planning/robot_model.cpp src/planning/planner.cpp)
mcdpr_module(trajectory trajectory SOURCES src/trajectory/cubic_spline.cpp
  src/trajectory/motion_profile.cpp src/trajectory/drive_profile.cpp
  src/trajectory/drive_motion.cpp src/trajectory/robot_commands.cpp
  src/trajectory/motion_check.cpp src/trajectory/motion_plan.cpp src/trajectory/replay_track.cpp
  src/trajectory/controlled_stop.cpp)
mcdpr_module(orchestration orchestration SOURCES src/orchestration/motion_planning.cpp
  src/orchestration/planning_request.cpp src/orchestration/replanner.cpp)
# mcdpr::core: the core's modules together.
add_library(mcdpr_core INTERFACE)
add_library(mcdpr::core ALIAS mcdpr_core)
set_target_properties(mcdpr_core PROPERTIES EXPORT_NAME core)
target_link_libraries(mcdpr_core INTERFACE mcdpr_orchestration)
set_property(GLOBAL APPEND PROPERTY MCDPR_EXPORTED mcdpr_core)

# Solver adapter: IPOPT is linked privately, so nothing else sees its headers.
# SuiteSparse's LDL and CAMD factor IPOPT's KKT systems (src/solvers/ldl_kkt_solver.h).
find_path(SUITESPARSE_INCLUDE_DIR suitesparse/ldl.h REQUIRED)
find_library(LDL_LIBRARY ldl REQUIRED)
find_library(CAMD_LIBRARY camd REQUIRED)
mcdpr_module(solvers ipopt SOURCES src/solvers/ipopt_solver.cpp src/solvers/ldl_kkt_solver.cpp
  src/solvers/supernodal_ldl.cpp src/solvers/ipopt_timers.cpp)
target_include_directories(mcdpr_ipopt PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(mcdpr_ipopt PRIVATE PkgConfig::IPOPT ${LDL_LIBRARY} ${CAMD_LIBRARY})

# I/O: scenario files in, plan files out.
mcdpr_module(io io SOURCES src/io/scenario_loader.cpp src/io/configurations_csv.cpp
  src/io/evaluation_report.cpp src/io/atomic_file.cpp src/io/staged_folder.cpp
  src/io/input_file.cpp src/io/plan_file.cpp src/io/motion_csv.cpp src/io/compare_csv.cpp
  src/io/report_html.cpp src/io/workspace_csv.cpp src/io/replay.cpp)
target_link_libraries(mcdpr_io PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
# The replay's scripts are compiled into mcdpr_io, so that every report.html is self-contained.
if(MCDPR_BUILD_REPLAY)
  find_file(MCDPR_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
  find_file(MCDPR_ORBIT_CONTROLS_JS OrbitControls.js
    PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH)
  if(MCDPR_THREE_JS AND MCDPR_ORBIT_CONTROLS_JS)
    message(STATUS "3D replay: built with ${MCDPR_THREE_JS}")
    set(replay_files ${MCDPR_THREE_JS} ${MCDPR_ORBIT_CONTROLS_JS}
      ${CMAKE_CURRENT_SOURCE_DIR}/src/io/replay/viewer.js)
    set(replay_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/replay_assets.cpp)
    add_custom_command(OUTPUT ${replay_cpp}
      COMMAND ${CMAKE_COMMAND} -DOUTPUT=${replay_cpp} -DNAMESPACE=mcdpr::io::replay
        -DNAMES=ThreeJs,OrbitControlsJs,ViewerJs "-DFILES=${replay_files}"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedText.cmake
      DEPENDS ${replay_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedText.cmake
      COMMENT "Embedding three.js and the replay viewer" VERBATIM)
    target_sources(mcdpr_io PRIVATE ${replay_cpp})
    target_include_directories(mcdpr_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/io)
    target_compile_definitions(mcdpr_io PRIVATE MCDPR_WITH_REPLAY=1)
  else()
    message(FATAL_ERROR "The 3D replay needs libjs-three (scripts/setup.sh installs it), or "
      "-DMCDPR_BUILD_REPLAY=OFF")
  endif()
endif()

# Simulation: the MuJoCo model and runner. Optional: the core builds and tests without it.
if(MCDPR_BUILD_SIMULATION)
  # MuJoCo's CMake config looks for OpenGL (libgl-dev) even though mj_step needs no display.
  find_package(mujoco 2.2 REQUIRED)
  mcdpr_module(simulation sim SOURCES src/simulation/mjcf_model.cpp
    src/simulation/simulator.cpp src/simulation/closed_loop.cpp src/simulation/report.cpp)
  target_link_libraries(mcdpr_sim PRIVATE mujoco::mujoco nlohmann_json::nlohmann_json)
endif()

# Figures: PLplot's cairo devices draw PNG and SVG headless. Optional, like the simulation.
if(MCDPR_BUILD_PLOTS)
  pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
  mcdpr_module(plotting plot SOURCES src/plotting/canvas.cpp src/plotting/figure_parts.cpp
    src/plotting/plan_figures.cpp src/plotting/run_figures.cpp)
  target_link_libraries(mcdpr_plot PRIVATE PkgConfig::PLPLOT)
endif()

# Report: the output folder of a plan (files, figures, report.html) for the CLI and Python.
mcdpr_module(report report SOURCES src/report/plan_folder.cpp)
if(MCDPR_BUILD_SIMULATION)
  target_sources(mcdpr_report PRIVATE src/report/simulation_page.cpp)
endif()
if(MCDPR_BUILD_PLOTS)
  target_compile_definitions(mcdpr_report PRIVATE MCDPR_WITH_PLOTS=1)
endif()

# The command-line program: a thin layer over the libraries.
add_executable(mcdpr
  apps/main.cpp
  apps/evaluate_command.cpp
  apps/plan_command.cpp
  apps/planning_run.cpp
  apps/interrupt.cpp
  apps/compare_command.cpp
  apps/workspace_command.cpp
  apps/report_run.cpp
  apps/output_folder.cpp
)
target_link_libraries(mcdpr PRIVATE mcdpr::core mcdpr::io mcdpr::report mcdpr::ipopt CLI11::CLI11)
target_compile_options(mcdpr PRIVATE ${MCDPR_WARNINGS})
target_compile_definitions(mcdpr PRIVATE MCDPR_VERSION="${PROJECT_VERSION}")
if(MCDPR_BUILD_SIMULATION)
  target_sources(mcdpr PRIVATE apps/simulate_command.cpp)
  target_link_libraries(mcdpr PRIVATE mcdpr::sim)
  target_compile_definitions(mcdpr PRIVATE MCDPR_WITH_SIMULATION=1)
endif()
if(MCDPR_BUILD_PLOTS)
  target_link_libraries(mcdpr PRIVATE mcdpr::plot)
  target_compile_definitions(mcdpr PRIVATE MCDPR_WITH_PLOTS=1)
endif()

if(MCDPR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MCDPR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(MCDPR_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(MCDPR_BUILD_PYTHON)
  add_subdirectory(python)
endif()

include(GNUInstallDirs)
get_property(exported GLOBAL PROPERTY MCDPR_EXPORTED)
install(TARGETS ${exported} EXPORT mcdprTargets)
install(TARGETS mcdpr)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(MCDPR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mcdpr)
install(EXPORT mcdprTargets NAMESPACE mcdpr:: DESTINATION ${MCDPR_CMAKE_DIR})
# The package: find_package(mcdpr CONFIG) in another project (tests/package/ builds one).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/mcdprConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mcdprConfig.cmake INSTALL_DESTINATION ${MCDPR_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mcdprConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mcdprConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/mcdprConfigVersion.cmake DESTINATION ${MCDPR_CMAKE_DIR})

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
option(MCDPR_BUILD_PYTHON "Build the Python module (pybind11; skipped when it is not installed)" ON)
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
  message(STATUS "Python module: skipped (not built with the sanitizers)")
  set(MCDPR_BUILD_PYTHON OFF)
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
    message(STATUS "Python module: skipped (pybind11-dev not found; scripts/setup.sh installs it)")
    set(MCDPR_BUILD_PYTHON OFF)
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

# Core: model, wrench feasibility, NLP assembly, planning. No I/O, no global state, no solver.
add_library(mcdpr_core
  src/model/geometry.cpp
  src/model/validation.cpp
  src/wrench/tipping.cpp
  src/wrench/available_wrench_set.cpp
  src/wrench/capacity_margin.cpp
  src/wrench/tension_distribution.cpp
  src/wrench/wrench_model.cpp
  src/wrench/workspace_map.cpp
  src/wrench/traction.cpp
  src/model/resample.cpp
  src/model/random_task.cpp
  src/nlp/problem.cpp
  src/nlp/parallel.cpp
  src/nlp/solver.cpp
  src/planning/keep_out_region.cpp
  src/planning/transcription.cpp
  src/planning/drive_transcription.cpp
  src/planning/plan.cpp
  src/planning/plan_check.cpp
  src/planning/grid_path.cpp
  src/planning/platform_path.cpp
  src/planning/initial_guess.cpp
  src/planning/greedy_planner.cpp
  src/planning/plan_metrics.cpp
  src/planning/transcription_planner.cpp
  src/planning/task_precheck.cpp
  src/planning/replanner.cpp
  src/trajectory/cubic_spline.cpp
  src/trajectory/motion_profile.cpp
  src/trajectory/drive_profile.cpp
  src/trajectory/drive_motion.cpp
  src/trajectory/robot_commands.cpp
  src/trajectory/motion_check.cpp
  src/trajectory/motion_planning.cpp
  src/trajectory/replay_track.cpp
)
set_target_properties(mcdpr_core PROPERTIES EXPORT_NAME core)
add_library(mcdpr::core ALIAS mcdpr_core)
target_include_directories(mcdpr_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mcdpr_core PUBLIC Eigen3::Eigen PRIVATE Threads::Threads)
# The headers use std::span and concepts: whoever includes them compiles as C++20.
target_compile_features(mcdpr_core PUBLIC cxx_std_20)
target_compile_options(mcdpr_core PRIVATE ${MCDPR_WARNINGS})

# Solver adapter: IPOPT is linked privately, so nothing else sees its headers.
# SuiteSparse's LDL and CAMD factor IPOPT's KKT systems (src/solvers/ldl_kkt_solver.h).
find_path(SUITESPARSE_INCLUDE_DIR suitesparse/ldl.h REQUIRED)
find_library(LDL_LIBRARY ldl REQUIRED)
find_library(CAMD_LIBRARY camd REQUIRED)
add_library(mcdpr_ipopt src/solvers/ipopt_solver.cpp src/solvers/ldl_kkt_solver.cpp
  src/solvers/supernodal_ldl.cpp
  src/solvers/ipopt_timers.cpp)
add_library(mcdpr::ipopt ALIAS mcdpr_ipopt)
set_target_properties(mcdpr_ipopt PROPERTIES EXPORT_NAME ipopt)
target_include_directories(mcdpr_ipopt PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(mcdpr_ipopt PUBLIC mcdpr::core
  PRIVATE PkgConfig::IPOPT ${LDL_LIBRARY} ${CAMD_LIBRARY})
target_compile_options(mcdpr_ipopt PRIVATE ${MCDPR_WARNINGS})

# I/O: scenario files in, plan files out.
add_library(mcdpr_io
  src/io/scenario_loader.cpp
  src/io/configurations_csv.cpp
  src/io/evaluation_report.cpp
  src/io/atomic_file.cpp
  src/io/staged_folder.cpp
  src/io/input_file.cpp
  src/io/plan_file.cpp
  src/io/motion_csv.cpp
  src/io/compare_csv.cpp
  src/io/report_html.cpp
  src/io/workspace_csv.cpp
  src/io/replay.cpp
)
set_target_properties(mcdpr_io PROPERTIES EXPORT_NAME io)
add_library(mcdpr::io ALIAS mcdpr_io)
target_link_libraries(mcdpr_io PUBLIC mcdpr::core nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
target_compile_options(mcdpr_io PRIVATE ${MCDPR_WARNINGS})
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
    message(STATUS "3D replay: skipped (libjs-three not found; scripts/setup.sh installs it)")
  endif()
endif()

# Simulation: the MuJoCo model and runner. Optional: the core builds and tests without it.
if(MCDPR_BUILD_SIMULATION)
  # MuJoCo's CMake config looks for OpenGL (libgl-dev) even though mj_step needs no display.
  find_package(mujoco 2.2 REQUIRED)
  add_library(mcdpr_sim src/simulation/mjcf_model.cpp src/simulation/simulator.cpp
    src/simulation/closed_loop.cpp
    src/simulation/report.cpp)
  add_library(mcdpr::sim ALIAS mcdpr_sim)
  set_target_properties(mcdpr_sim PROPERTIES EXPORT_NAME sim)
  target_link_libraries(mcdpr_sim PUBLIC mcdpr::core PRIVATE mujoco::mujoco nlohmann_json::nlohmann_json)
  target_compile_options(mcdpr_sim PRIVATE ${MCDPR_WARNINGS})
endif()

# Figures: PLplot's cairo devices draw PNG and SVG headless. Optional, like the simulation.
if(MCDPR_BUILD_PLOTS)
  pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
  add_library(mcdpr_plot src/plotting/canvas.cpp src/plotting/figures.cpp)
  add_library(mcdpr::plot ALIAS mcdpr_plot)
  set_target_properties(mcdpr_plot PROPERTIES EXPORT_NAME plot)
  target_link_libraries(mcdpr_plot PUBLIC mcdpr::core PRIVATE PkgConfig::PLPLOT)
  target_compile_options(mcdpr_plot PRIVATE ${MCDPR_WARNINGS})
endif()

# Report: the output folder of a plan (files, figures, report.html) for the CLI and Python.
add_library(mcdpr_report src/report/plan_folder.cpp)
add_library(mcdpr::report ALIAS mcdpr_report)
set_target_properties(mcdpr_report PROPERTIES EXPORT_NAME report)
target_link_libraries(mcdpr_report PUBLIC mcdpr::core mcdpr::io)
target_compile_options(mcdpr_report PRIVATE ${MCDPR_WARNINGS})
if(MCDPR_BUILD_PLOTS)
  target_link_libraries(mcdpr_report PRIVATE mcdpr::plot)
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
install(TARGETS mcdpr_core mcdpr_io mcdpr_ipopt mcdpr_report EXPORT mcdprTargets)
if(MCDPR_BUILD_SIMULATION)
  install(TARGETS mcdpr_sim EXPORT mcdprTargets)
endif()
if(MCDPR_BUILD_PLOTS)
  install(TARGETS mcdpr_plot EXPORT mcdprTargets)
endif()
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

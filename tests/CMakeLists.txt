# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
find_package(Qhull 8.0 REQUIRED CONFIG)
include(GoogleTest)

add_library(mcdpr_test_support INTERFACE)
target_include_directories(mcdpr_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mcdpr_test_support INTERFACE
  MCDPR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  MCDPR_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MCDPR_CLI="$<TARGET_FILE:mcdpr>")

function(mcdpr_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE mcdpr_test_support GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${MCDPR_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

mcdpr_test(test_jet test_jet.cpp)
target_link_libraries(test_jet PRIVATE mcdpr::core)

# qhull 2020.2's C++ headers use constructor template-ids, which C++20 no longer accepts: they
# are compiled apart, as C++17, behind qhull_facets.h.
add_library(mcdpr_test_qhull STATIC qhull_facets.cpp)
set_target_properties(mcdpr_test_qhull PROPERTIES CXX_STANDARD 17)
target_link_libraries(mcdpr_test_qhull PUBLIC Qhull::qhullcpp Qhull::qhull_r)
mcdpr_test(test_wrench test_wrench.cpp)
target_link_libraries(test_wrench PRIVATE mcdpr::core mcdpr_test_qhull)

mcdpr_test(test_scenario_loader test_scenario_loader.cpp)
target_link_libraries(test_scenario_loader PRIVATE mcdpr::core mcdpr::io)

mcdpr_test(test_cli test_cli.cpp)
add_dependencies(test_cli mcdpr)
target_link_libraries(test_cli PRIVATE mcdpr::core nlohmann_json::nlohmann_json)
if(MCDPR_THREE_JS AND MCDPR_ORBIT_CONTROLS_JS)
  target_compile_definitions(test_cli PRIVATE MCDPR_WITH_REPLAY=1)
endif()
if(MCDPR_BUILD_SIMULATION)
  target_compile_definitions(test_cli PRIVATE MCDPR_WITH_SIMULATION=1)
endif()

mcdpr_test(test_cli_files test_cli_files.cpp)
add_dependencies(test_cli_files mcdpr)
mcdpr_test(test_cli_inputs test_cli_inputs.cpp)
add_dependencies(test_cli_inputs mcdpr)
if(MCDPR_BUILD_SIMULATION)
  target_compile_definitions(test_cli_inputs PRIVATE MCDPR_WITH_SIMULATION=1)
  mcdpr_test(test_cli_signals test_cli_signals.cpp)
  add_dependencies(test_cli_signals mcdpr)
endif()

mcdpr_test(test_transcription test_transcription.cpp)
target_link_libraries(test_transcription PRIVATE mcdpr::core mcdpr::io)

mcdpr_test(test_drive test_drive.cpp)
target_link_libraries(test_drive PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

mcdpr_test(test_planner test_planner.cpp)
target_link_libraries(test_planner PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

mcdpr_test(test_keep_out test_keep_out.cpp)
target_link_libraries(test_keep_out PRIVATE mcdpr::core)

mcdpr_test(test_trajectory test_trajectory.cpp)
target_link_libraries(test_trajectory PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

mcdpr_test(test_greedy test_greedy.cpp)
target_link_libraries(test_greedy PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

if(MCDPR_BUILD_SIMULATION)
  mcdpr_test(test_simulation test_simulation.cpp)
  target_link_libraries(test_simulation PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt mcdpr::sim
                        mujoco::mujoco)
endif()

mcdpr_test(test_reliability test_reliability.cpp)
target_link_libraries(test_reliability PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

if(MCDPR_BUILD_PLOTS)
  mcdpr_test(test_plotting test_plotting.cpp)
  # canvas.h is internal to mcdpr::plot: the test draws an empty frame with it.
  target_include_directories(test_plotting PRIVATE ${PROJECT_SOURCE_DIR}/src/plotting)
  target_link_libraries(test_plotting PRIVATE mcdpr::core mcdpr::io mcdpr::plot PkgConfig::PLPLOT)
  target_compile_definitions(test_cli PRIVATE MCDPR_WITH_PLOTS=1)
endif()

mcdpr_test(test_replay test_replay.cpp)
target_link_libraries(test_replay PRIVATE mcdpr::core mcdpr::io nlohmann_json::nlohmann_json)

mcdpr_test(test_traction test_traction.cpp)
target_link_libraries(test_traction PRIVATE mcdpr::core mcdpr::io)

mcdpr_test(test_problem test_problem.cpp)
target_link_libraries(test_problem PRIVATE mcdpr::core)

mcdpr_test(test_solvers test_solvers.cpp)
# The solver adapter's private headers, and IPOPT's MA27 entry points the test calls directly.
target_include_directories(test_solvers PRIVATE ${PROJECT_SOURCE_DIR}/src/solvers)
target_link_libraries(test_solvers PRIVATE mcdpr::core mcdpr::ipopt PkgConfig::IPOPT)

# The installed package from another project (tests/package/): install, configure, build, run.
add_test(NAME Package.AConsumerBuildsAndRunsAgainstTheInstalledTree
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
    -DSCENARIO=${CMAKE_SOURCE_DIR}/examples/mopick_scenario1.yaml
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)

# The 3D replay in a real browser (tests/browser/): Debian's chromium and chromedriver through
# python3-selenium, on pages the program writes.
if(MCDPR_THREE_JS AND MCDPR_ORBIT_CONTROLS_JS AND MCDPR_BUILD_SIMULATION AND MCDPR_BUILD_PLOTS)
  find_program(MCDPR_CHROMIUM chromium)
  find_program(MCDPR_CHROMEDRIVER chromedriver)
  execute_process(COMMAND /usr/bin/python3 -c "import selenium, PIL, pytest"
    RESULT_VARIABLE browser_python OUTPUT_QUIET ERROR_QUIET)
  if(MCDPR_CHROMIUM AND MCDPR_CHROMEDRIVER AND browser_python EQUAL 0)
    message(STATUS "Browser tests: ${MCDPR_CHROMIUM} with ${MCDPR_CHROMEDRIVER}")
    add_test(NAME Browser.replay
      COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/browser)
    set_tests_properties(Browser.replay PROPERTIES TIMEOUT 600 ENVIRONMENT
      "MCDPR_BINARY=$<TARGET_FILE:mcdpr>;MCDPR_EXAMPLES_DIR=${CMAKE_SOURCE_DIR}/examples")
  else()
    message(STATUS "Browser tests: skipped (chromium, chromium-driver, python3-selenium or "
      "python3-pil missing; scripts/setup.sh installs them)")
  endif()
endif()

if(MCDPR_BUILD_SIMULATION)
  # One process for the whole suite: its tests share scenario 1's plan (6 s to make).
  add_executable(test_replanner test_replanner.cpp)
  target_link_libraries(test_replanner PRIVATE mcdpr_test_support GTest::gtest GTest::gtest_main
    mcdpr::core mcdpr::io mcdpr::ipopt mcdpr::sim)
  target_compile_options(test_replanner PRIVATE ${MCDPR_WARNINGS})
  add_test(NAME Replanner.suite COMMAND test_replanner)
endif()

# The random-task suite's tests plan tasks for up to a minute each: labelled `suite`, so that a
# quick run leaves them out (ctest -LE suite).
add_executable(test_random_tasks test_random_tasks.cpp)
target_link_libraries(test_random_tasks PRIVATE mcdpr_test_support GTest::gtest GTest::gtest_main
                      mcdpr::core mcdpr::io mcdpr::ipopt)
target_compile_options(test_random_tasks PRIVATE ${MCDPR_WARNINGS})
gtest_discover_tests(test_random_tasks DISCOVERY_TIMEOUT 60 PROPERTIES LABELS suite)

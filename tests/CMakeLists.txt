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

# Every test has one label (ctest -L / -LE): unit (the libraries), cli (the program), python,
# browser; slow (plans a bundled scenario end to end: seconds here, minutes sanitized),
# unsanitized (means nothing under the sanitizers: timing bounds, address-space limits, a
# consumer built without them), suite (the random-task suite, up to a minute per task).
# mcdpr_test(<exe> <label> SOURCES ... [SLOW gtest-patterns] [UNSANITIZED gtest-patterns]): the
# executable's tests under <label>, those matching a pattern under slow or unsanitized instead.
# (One label each: CMake 3.25's gtest_discover_tests cannot pass a list as a property.)
function(mcdpr_test name label)
  cmake_parse_arguments(T "" "" "SOURCES;SLOW;UNSANITIZED" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE mcdpr_test_support GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${MCDPR_WARNINGS})
  set(marked ${T_SLOW} ${T_UNSANITIZED})
  if(NOT marked)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
    return()
  endif()
  list(JOIN marked ":" others)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${others}"
    PROPERTIES LABELS ${label})
  foreach(mark IN ITEMS SLOW UNSANITIZED)
    if(T_${mark})
      list(JOIN T_${mark} ":" filter)
      string(TOLOWER ${mark} extra)
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${filter}"
        PROPERTIES LABELS ${extra})
    endif()
  endforeach()
endfunction()

mcdpr_test(test_jet unit SOURCES test_jet.cpp)
target_link_libraries(test_jet PRIVATE mcdpr::core)

# qhull 2020.2's C++ headers use constructor template-ids, which C++20 no longer accepts: they
# are compiled apart, as C++17, behind qhull_facets.h.
add_library(mcdpr_test_qhull STATIC qhull_facets.cpp)
set_target_properties(mcdpr_test_qhull PROPERTIES CXX_STANDARD 17)
target_link_libraries(mcdpr_test_qhull PUBLIC Qhull::qhullcpp Qhull::qhull_r)
mcdpr_test(test_wrench unit SOURCES test_wrench.cpp)
target_link_libraries(test_wrench PRIVATE mcdpr::core mcdpr_test_qhull)

mcdpr_test(test_general_wrench unit SOURCES test_general_wrench.cpp
  SLOW GeneralWrench.TheFixedEightCableRobotsMarginIsTheHulls*)
target_link_libraries(test_general_wrench PRIVATE mcdpr::core mcdpr::io mcdpr_test_qhull)

mcdpr_test(test_scenario_loader unit SOURCES test_scenario_loader.cpp)
target_link_libraries(test_scenario_loader PRIVATE mcdpr::core mcdpr::io)

# The program end to end, one executable per command; each sees what the build holds.
function(mcdpr_cli_test name)
  mcdpr_test(${name} cli SOURCES ${name}.cpp ${ARGN})
  add_dependencies(${name} mcdpr)
  target_link_libraries(${name} PRIVATE mcdpr::core nlohmann_json::nlohmann_json)
  foreach(part IN ITEMS REPLAY SIMULATION PLOTS)
    if(MCDPR_BUILD_${part})
      target_compile_definitions(${name} PRIVATE MCDPR_WITH_${part}=1)
    endif()
  endforeach()
endfunction()
mcdpr_cli_test(test_cli_evaluate)
mcdpr_cli_test(test_cli_plan
  SLOW CliPlan.WritesAPlanFileAndExitsZero Bundled/CliDrivePlan.*
  UNSANITIZED CliPlan.SigintStops*)
mcdpr_cli_test(test_cli_compare SLOW CliCompare.* CliFigures.Compare*)
mcdpr_cli_test(test_cli_simulate
  SLOW CliSimulate.WritesTheRunAndItsVerdictBesideThePlan CliSimulate.Replanning*)
mcdpr_cli_test(test_cli_figures)
mcdpr_cli_test(test_cli_workspace)

mcdpr_test(test_cli_files cli SOURCES test_cli_files.cpp
  SLOW CliFiles.AFullDisk*)
add_dependencies(test_cli_files mcdpr)
mcdpr_test(test_cli_inputs cli SOURCES test_cli_inputs.cpp)
add_dependencies(test_cli_inputs mcdpr)
if(MCDPR_BUILD_SIMULATION)
  target_compile_definitions(test_cli_inputs PRIVATE MCDPR_WITH_SIMULATION=1)
  mcdpr_test(test_cli_signals cli SOURCES test_cli_signals.cpp
  UNSANITIZED CliSignals.*)
  add_dependencies(test_cli_signals mcdpr)
endif()

mcdpr_test(test_transcription unit SOURCES test_transcription.cpp)
target_link_libraries(test_transcription PRIVATE mcdpr::core mcdpr::io)

mcdpr_test(test_drive unit SOURCES test_drive.cpp
  SLOW DriveProfile.* MovingObstacles.APlanThatKnowsTheCrossingAvoidsIt
    ScenarioTwo/EveryDriveBlock.*)
target_link_libraries(test_drive PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

mcdpr_test(test_planner unit SOURCES test_planner.cpp
  SLOW Planner.AFloorOfThreeHundredMetres* Planner.StraightFormation* Planner.BundledTasksPassThePrecheck Planner.SixBases
    Planner.WarmStart* Threads.* MultiStart.ThePaperFormulation* WarmStart.*
    Examples/BundledScenario.*)
target_link_libraries(test_planner PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

mcdpr_test(test_grid_path unit SOURCES test_grid_path.cpp)
target_link_libraries(test_grid_path PRIVATE mcdpr::planning)

mcdpr_test(test_writers unit SOURCES test_writers.cpp)
target_link_libraries(test_writers PRIVATE mcdpr::core mcdpr::io)

mcdpr_test(test_keep_out unit SOURCES test_keep_out.cpp)
target_link_libraries(test_keep_out PRIVATE mcdpr::core)

mcdpr_test(test_trajectory unit SOURCES test_trajectory.cpp
  SLOW RobotCommands.WheelSpeeds* RobotCommands.DrivenPaths* MotionPlanning.* CommandFiles.*)
target_link_libraries(test_trajectory PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

mcdpr_test(test_greedy unit SOURCES test_greedy.cpp
  SLOW Comparison.* Greedy.SixBases Examples/BundledGreedy.*)
target_link_libraries(test_greedy PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

if(MCDPR_BUILD_SIMULATION)
  mcdpr_test(test_simulation unit SOURCES test_simulation.cpp
  SLOW MovingObstacleSimulation.* Examples/BundledSimulation.*)
  target_link_libraries(test_simulation PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt mcdpr::sim
                        mujoco::mujoco)
endif()

mcdpr_test(test_reliability unit SOURCES test_reliability.cpp)
target_link_libraries(test_reliability PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

if(MCDPR_BUILD_PLOTS)
  mcdpr_test(test_plotting unit SOURCES test_plotting.cpp)
  # canvas.h is internal to mcdpr::plot: the test draws an empty frame with it.
  target_include_directories(test_plotting PRIVATE ${PROJECT_SOURCE_DIR}/src/plotting)
  target_link_libraries(test_plotting PRIVATE mcdpr::core mcdpr::io mcdpr::plot PkgConfig::PLPLOT)
endif()

mcdpr_test(test_replay unit SOURCES test_replay.cpp)
target_link_libraries(test_replay PRIVATE mcdpr::core mcdpr::io nlohmann_json::nlohmann_json)
if(MCDPR_BUILD_REPLAY)
  target_compile_definitions(test_replay PRIVATE MCDPR_WITH_REPLAY=1)
endif()

mcdpr_test(test_traction unit SOURCES test_traction.cpp)
target_link_libraries(test_traction PRIVATE mcdpr::core mcdpr::io)

mcdpr_test(test_problem unit SOURCES test_problem.cpp
  UNSANITIZED ParallelEvaluation.WorksWithTheWorkers*)
target_link_libraries(test_problem PRIVATE mcdpr::core)

mcdpr_test(test_solvers unit SOURCES test_solvers.cpp)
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
set_tests_properties(Package.AConsumerBuildsAndRunsAgainstTheInstalledTree PROPERTIES
  LABELS unsanitized)

# The 3D replay in a real browser (tests/browser/): Debian's chromium and chromedriver through
# python3-selenium, on pages the program writes. A machine that cannot run them fails here, unless
# they are switched off (-DMCDPR_BUILD_BROWSER_TESTS=OFF).
if(MCDPR_BUILD_BROWSER_TESTS)
  if(NOT (MCDPR_BUILD_REPLAY AND MCDPR_BUILD_SIMULATION AND MCDPR_BUILD_PLOTS))
    message(FATAL_ERROR "The browser tests need the replay, the simulation and the plots: "
      "build them, or configure with -DMCDPR_BUILD_BROWSER_TESTS=OFF")
  endif()
  find_program(MCDPR_CHROMIUM chromium)
  find_program(MCDPR_CHROMEDRIVER chromedriver)
  execute_process(COMMAND /usr/bin/python3 -c "import selenium, PIL, pytest"
    RESULT_VARIABLE browser_python OUTPUT_QUIET ERROR_QUIET)
  if(NOT (MCDPR_CHROMIUM AND MCDPR_CHROMEDRIVER AND browser_python EQUAL 0))
    message(FATAL_ERROR "The browser tests need chromium, chromium-driver, python3-selenium and "
      "python3-pil (scripts/setup.sh installs them), or -DMCDPR_BUILD_BROWSER_TESTS=OFF")
  endif()
  message(STATUS "Browser tests: ${MCDPR_CHROMIUM} with ${MCDPR_CHROMEDRIVER}")
  add_test(NAME Browser.replay
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/browser)
  set_tests_properties(Browser.replay PROPERTIES TIMEOUT 600 LABELS browser ENVIRONMENT
    "MCDPR_BINARY=$<TARGET_FILE:mcdpr>;MCDPR_EXAMPLES_DIR=${CMAKE_SOURCE_DIR}/examples")
endif()

if(MCDPR_BUILD_SIMULATION)
  # Each test plans scenario 1 once (6 s) in its own process.
  mcdpr_test(test_replanner unit SOURCES test_replanner.cpp SLOW *)
  target_link_libraries(test_replanner PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt mcdpr::sim)
endif()

mcdpr_test(test_random_tasks suite SOURCES test_random_tasks.cpp)
target_link_libraries(test_random_tasks PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)

# The layer check of the configure step (cmake/Layers.cmake), on this tree and on one whose
# planning module includes the orchestration above it.
add_test(NAME Layers.EveryIncludeOfTheTreePointsDown
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
    -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
add_test(NAME Layers.AnUpwardIncludeIsRefusedNamingTheFileAndTheLayers
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/upward_include
    -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(Layers.EveryIncludeOfTheTreePointsDown PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "every include points down")
set_tests_properties(Layers.AnUpwardIncludeIsRefusedNamingTheFileAndTheLayers PROPERTIES
  LABELS unit PASS_REGULAR_EXPRESSION
  "src/planning/upward.cpp: #include \"mcdpr/orchestration/replanner.h\": planning may include only planning, wrench, nlp, kinematics, model, autodiff, common")

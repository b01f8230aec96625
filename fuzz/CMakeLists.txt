# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets: configure with clang, e.g.
#   CXX=clang++ cmake -S . -B build-fuzz -DMCDPR_BUILD_FUZZERS=ON -DMCDPR_BUILD_TESTS=OFF \
#     -DMCDPR_BUILD_BENCHMARKS=OFF -DMCDPR_BUILD_SIMULATION=OFF
#   cmake --build build-fuzz --target fuzz_scenario_loader
#   ./build-fuzz/fuzz/fuzz_scenario_loader -max_total_time=600 fuzz/corpus examples tests/data/bad
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MCDPR_BUILD_FUZZERS needs clang (libFuzzer): set CXX=clang++")
endif()
add_executable(fuzz_scenario_loader fuzz_scenario_loader.cpp)
target_link_libraries(fuzz_scenario_loader PRIVATE mcdpr::core mcdpr::io)
target_compile_options(fuzz_scenario_loader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_scenario_loader PRIVATE -fsanitize=fuzzer,address,undefined)

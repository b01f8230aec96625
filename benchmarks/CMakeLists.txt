# SPDX-License-Identifier: BSD-3-Clause
find_package(benchmark REQUIRED)

# A benchmark program: its source, the project's libraries it links, the examples' folder.
# GOOGLE: a Google Benchmark program (its main from the library).
function(mcdpr_benchmark name)
  cmake_parse_arguments(ARG "GOOGLE" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  if(ARG_GOOGLE)
    target_link_libraries(${name} PRIVATE benchmark::benchmark benchmark::benchmark_main)
  endif()
  target_compile_definitions(${name} PRIVATE MCDPR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  target_compile_options(${name} PRIVATE ${MCDPR_WARNINGS})
endfunction()

mcdpr_benchmark(bench_wrench GOOGLE LIBS mcdpr::core mcdpr::io)
mcdpr_benchmark(bench_transcription GOOGLE LIBS mcdpr::core mcdpr::io)
mcdpr_benchmark(bench_planner GOOGLE LIBS mcdpr::core mcdpr::io mcdpr::ipopt)
if(MCDPR_BUILD_SIMULATION)
  mcdpr_benchmark(bench_simulation GOOGLE LIBS mcdpr::core mcdpr::io mcdpr::ipopt mcdpr::sim)
  mcdpr_benchmark(bench_replanner GOOGLE LIBS mcdpr::core mcdpr::io mcdpr::ipopt mcdpr::sim)
endif()

mcdpr_benchmark(bench_figures GOOGLE LIBS mcdpr::core mcdpr::io)
if(MCDPR_BUILD_PLOTS)
  target_link_libraries(bench_figures PRIVATE mcdpr::plot)
  target_compile_definitions(bench_figures PRIVATE MCDPR_WITH_PLOTS=1)
endif()

# The random-task suite: a program of its own (one row per task), not a Google Benchmark.
mcdpr_benchmark(bench_random_tasks LIBS mcdpr::core mcdpr::io mcdpr::ipopt)
if(MCDPR_BUILD_SIMULATION)
  target_link_libraries(bench_random_tasks PRIVATE mcdpr::sim)
  target_compile_definitions(bench_random_tasks PRIVATE MCDPR_WITH_SIMULATION=1)
endif()

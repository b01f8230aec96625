find_package(benchmark REQUIRED)

add_executable(bench_wrench bench_wrench.cpp)
target_link_libraries(bench_wrench PRIVATE mcdpr::core benchmark::benchmark benchmark::benchmark_main)
target_compile_options(bench_wrench PRIVATE ${MCDPR_WARNINGS})

find_package(benchmark REQUIRED)
add_executable(sepdyn_bench rhs_benchmark.cpp simulation_benchmark.cpp)
target_link_libraries(sepdyn_bench PRIVATE sepdyn sepdyn_options benchmark::benchmark_main)

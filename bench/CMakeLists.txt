find_package(benchmark REQUIRED)
add_executable(sepdyn_bench rhs_benchmark.cpp simulation_benchmark.cpp reduction_benchmark.cpp
  whole_run_benchmark.cpp whole_process_benchmark.cpp delay_benchmark.cpp sweep_benchmark.cpp)
target_link_libraries(sepdyn_bench PRIVATE sepdyn sepdyn_options benchmark::benchmark_main)
target_compile_definitions(sepdyn_bench PRIVATE SEPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SEPDYN_CLI="$<TARGET_FILE:sepdyn_cli>")
add_dependencies(sepdyn_bench sepdyn_cli)

add_executable(sepdyn_case2_once case2_once.cpp)
target_link_libraries(sepdyn_case2_once PRIVATE sepdyn sepdyn_options)

add_executable(sepdyn_rhs_calls rhs_calls.cpp)
target_link_libraries(sepdyn_rhs_calls PRIVATE sepdyn sepdyn_options)
if(SEPDYN_MPI_BUILT)
  target_compile_definitions(sepdyn_bench PRIVATE SEPDYN_MPIRUN="${MPIEXEC_EXECUTABLE}")
endif()

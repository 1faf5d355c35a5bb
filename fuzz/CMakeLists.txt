# the scenario fuzzer (clang's libFuzzer); `make fuzz` builds and runs it
add_library(sepdyn_fuzz_input STATIC scenario_input.cpp)
target_include_directories(sepdyn_fuzz_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sepdyn_fuzz_input PUBLIC sepdyn PRIVATE sepdyn_options)
if(SEPDYN_FUZZ)
  add_executable(scenario_fuzzer scenario_fuzzer.cpp)
  target_link_libraries(scenario_fuzzer PRIVATE sepdyn_fuzz_input sepdyn_options)
  target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
endif()

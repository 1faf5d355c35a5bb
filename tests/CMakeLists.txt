find_package(GTest REQUIRED)
include(GoogleTest)

add_library(sepdyn_test_support STATIC support/test_models.cpp support/alloc_counter.cpp)
target_include_directories(sepdyn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sepdyn_test_support PUBLIC sepdyn sepdyn_options GTest::gtest GTest::gmock)

set(SEPDYN_TESTS
  model/motion_profile_test.cpp
  model/model_test.cpp
  model/paper_biped_test.cpp
  dynamics/kinematics_test.cpp
  dynamics/dynamics_test.cpp
  contact/contact_test.cpp
  contact/constrained_dynamics_test.cpp
  sim/integrator_test.cpp
  sim/allocation_test.cpp
  reference/pendulum_test.cpp
  reference/conservation_test.cpp
  reference/double_support_test.cpp
  reference/reduction_test.cpp
)
foreach(source ${SEPDYN_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE sepdyn_test_support GTest::gtest_main)
  # count heap allocations made anywhere in the binary (see support/alloc_counter.hpp)
  target_link_options(${name} PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

add_test(NAME cli_run_default COMMAND sepdyn_cli run -q -o ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
set_tests_properties(cli_run_default PROPERTIES PASS_REGULAR_EXPRESSION "foot3: shear")
add_test(NAME cli_rejects_unknown_builtin COMMAND sepdyn_cli run --builtin nope)
set_tests_properties(cli_rejects_unknown_builtin PROPERTIES WILL_FAIL TRUE)

find_package(GTest REQUIRED)
include(GoogleTest)

add_library(sepdyn_test_support STATIC support/test_models.cpp support/recorded_gaps.cpp)
# the allocation counter replaces malloc for the whole binary: linked as an object into every
# test (a static library would drop it from binaries that never name it)
add_library(sepdyn_alloc_counter OBJECT support/alloc_counter.cpp)
target_include_directories(sepdyn_alloc_counter PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sepdyn_alloc_counter PRIVATE sepdyn_options)
target_include_directories(sepdyn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sepdyn_test_support PUBLIC sepdyn sepdyn_options GTest::gtest GTest::gmock)

set(SEPDYN_TESTS
  model/motion_profile_test.cpp
  model/model_test.cpp
  model/paper_biped_test.cpp
  model/skateboard_test.cpp
  model/sea_spectrum_test.cpp
  model/band_noise_test.cpp
  model/rao_test.cpp
  dynamics/kinematics_test.cpp
  dynamics/dynamics_test.cpp
  contact/contact_test.cpp
  contact/constrained_dynamics_test.cpp
  contact/compliant_contact_test.cpp
  sim/integrator_test.cpp
  sim/allocation_test.cpp
  sim/base_profile_cache_test.cpp
  sim/simulator_test.cpp
  reference/pendulum_test.cpp
  reference/conservation_test.cpp
  reference/double_support_test.cpp
  reference/reduction_test.cpp
  reference/paper_cases_test.cpp
  reference/energy_account_test.cpp
  reference/out_of_plane_test.cpp
  io/scenario_file_test.cpp
  io/scenario_spec_test.cpp
  io/csv_test.cpp
  io/overlay_report_test.cpp
  io/study_file_test.cpp
  separation/separation_test.cpp
  separation/mode_consistency_test.cpp
  separation/contact_invariants_test.cpp
  separation/impact_law_test.cpp
  separation/redundant_landing_test.cpp
  bodies/subsystems_test.cpp
  bodies/surf_test.cpp
  bodies/springboard_test.cpp
  bodies/diving_test.cpp
  bodies/stack_test.cpp
  bodies/platform_subsystem_test.cpp
  bodies/carry_test.cpp
  bodies/rolling_resistance_test.cpp
  bodies/sagittal_board_test.cpp
  study/reduction_study_test.cpp
  analysis/second_reduction_test.cpp
  analysis/linearization_test.cpp
  analysis/minimal_chart_test.cpp
  analysis/domain_of_attraction_test.cpp
  analysis/stability_along_test.cpp
  study/sweep_test.cpp
  analysis/motion_sickness_test.cpp
  standing/tipping_test.cpp
  standing/torque_feedback_test.cpp
  standing/force_senses_test.cpp
  study/random_sweep_test.cpp
  standing/delay_margin_test.cpp
  standing/delayed_simulation_test.cpp
  standing/finite_foot_test.cpp
  standing/sensory_feedback_test.cpp
  standing/deficits_test.cpp
  standing/human_model_test.cpp
  standing/stability_chart_test.cpp
  standing/strategies_test.cpp
)
foreach(source ${SEPDYN_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} $<TARGET_OBJECTS:sepdyn_alloc_counter>)
  target_link_libraries(${name} PRIVATE sepdyn_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SEPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # count heap allocations made anywhere in the binary (see support/alloc_counter.hpp)
  target_link_options(${name} PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

# rewrites the paper's case files into subsystems
target_link_libraries(platform_subsystem_test PRIVATE yaml-cpp)

# the scenario document, a private part of the readers
add_executable(scenario_document_test io/scenario_document_test.cpp)
target_include_directories(scenario_document_test PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
target_link_libraries(scenario_document_test PRIVATE sepdyn_test_support GTest::gtest_main
                      yaml-cpp)
target_compile_definitions(scenario_document_test PRIVATE SEPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scenario_document_test DISCOVERY_TIMEOUT 60)

# every file of the fuzz corpus ends in a result or an InputError, never an internal error
add_executable(fuzz_corpus_test io/fuzz_corpus_test.cpp)
target_link_libraries(fuzz_corpus_test PRIVATE sepdyn_test_support sepdyn_fuzz_input
                      GTest::gtest_main)
target_compile_definitions(fuzz_corpus_test PRIVATE SEPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fuzz_corpus_test DISCOVERY_TIMEOUT 60)

# the integrators' private parts, against SUNDIALS directly
add_executable(erk_order_test sim/erk_order_test.cpp)
target_include_directories(erk_order_test PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
target_link_libraries(erk_order_test PRIVATE sepdyn_test_support GTest::gtest_main
                      SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
gtest_discover_tests(erk_order_test DISCOVERY_TIMEOUT 60)
add_executable(recent_derivatives_test sim/recent_derivatives_test.cpp)
target_include_directories(recent_derivatives_test PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
target_link_libraries(recent_derivatives_test PRIVATE sepdyn_test_support GTest::gtest_main
                      SUNDIALS::nvecserial_shared)
target_compile_definitions(recent_derivatives_test PRIVATE SEPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(recent_derivatives_test DISCOVERY_TIMEOUT 60)
add_executable(vector_ops_test sim/vector_ops_test.cpp $<TARGET_OBJECTS:sepdyn_alloc_counter>)
target_include_directories(vector_ops_test PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
target_link_libraries(vector_ops_test PRIVATE sepdyn_test_support GTest::gtest_main
                      SUNDIALS::nvecserial_shared)
gtest_discover_tests(vector_ops_test DISCOVERY_TIMEOUT 60)
add_executable(dense_lu_solver_test sim/dense_lu_solver_test.cpp
               $<TARGET_OBJECTS:sepdyn_alloc_counter>)
target_include_directories(dense_lu_solver_test PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
target_link_libraries(dense_lu_solver_test PRIVATE sepdyn_test_support GTest::gtest_main
                      SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
                      SUNDIALS::sunmatrixdense_shared)
gtest_discover_tests(dense_lu_solver_test DISCOVERY_TIMEOUT 60)
add_executable(difference_jacobian_test sim/difference_jacobian_test.cpp
               $<TARGET_OBJECTS:sepdyn_alloc_counter>)
target_include_directories(difference_jacobian_test PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
target_compile_definitions(difference_jacobian_test PRIVATE
                           SEPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(difference_jacobian_test PRIVATE sepdyn_test_support GTest::gtest_main
                      SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared)
gtest_discover_tests(difference_jacobian_test DISCOVERY_TIMEOUT 60)
foreach(name vector_ops_test dense_lu_solver_test difference_jacobian_test)
  target_link_options(${name} PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
endforeach()

add_test(NAME cli_run_default COMMAND sepdyn_cli run -q --force -o ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
set_tests_properties(cli_run_default PROPERTIES PASS_REGULAR_EXPRESSION "foot3: shear")

# the command
add_test(NAME cli_contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli.sh
         $<TARGET_FILE:sepdyn_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_contract)
set_tests_properties(cli_contract PROPERTIES PASS_REGULAR_EXPRESSION "cli OK")

# every sepdyn command the README and docs/ show runs as shown
add_test(NAME docs_commands COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_docs.sh
         $<TARGET_FILE:sepdyn_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/docs_commands)
set_tests_properties(docs_commands PROPERTIES PASS_REGULAR_EXPRESSION "docs OK" TIMEOUT 900)

# every example scenario runs
file(GLOB_RECURSE SEPDYN_EXAMPLE_FILES ${PROJECT_SOURCE_DIR}/examples/*.yaml)
foreach(example ${SEPDYN_EXAMPLE_FILES})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/examples ${example})
  string(REGEX REPLACE "[/.]" "_" name ${rel})
  add_test(NAME example_${name} COMMAND sepdyn_cli run ${example} -q --force -o ${CMAKE_CURRENT_BINARY_DIR}/examples/${name})
endforeach()

# the report in a real browser (Chromium headless), when one is installed
find_program(SEPDYN_CHROMIUM NAMES chromium chromium-browser)
if(SEPDYN_CHROMIUM)
  add_test(NAME report_in_chromium COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_report.sh
           $<TARGET_FILE:sepdyn_cli> ${SEPDYN_CHROMIUM} ${CMAKE_CURRENT_BINARY_DIR}/report_check)
  set_tests_properties(report_in_chromium PROPERTIES PASS_REGULAR_EXPRESSION "report OK" TIMEOUT 480)
else()
  message(STATUS "chromium not found: the report_in_chromium test is not registered (apt-get install chromium)")
endif()

# the Python package (pytest, Debian's), when it is built; alone, since it times two threads
if(SEPDYN_PYTHON_BUILT)
  add_test(NAME python_package COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_package PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SEPDYN_CLI=$<TARGET_FILE:sepdyn_cli>;SEPDYN_SOURCE=${PROJECT_SOURCE_DIR}"
    RUN_SERIAL TRUE TIMEOUT 300)
endif()

# a sweep over 2 MPI ranks against the threaded one (and Python's), when OpenMPI is built in
if(SEPDYN_MPI_BUILT)
  find_program(SEPDYN_MPIRUN NAMES mpirun REQUIRED)
  set(SEPDYN_MPI_PYTHON "")
  if(SEPDYN_PYTHON_BUILT)
    set(SEPDYN_MPI_PYTHON ${PROJECT_BINARY_DIR}/python)
  endif()
  add_test(NAME sweep_over_mpi COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_mpi.sh
           $<TARGET_FILE:sepdyn_cli> ${SEPDYN_MPIRUN} ${PROJECT_SOURCE_DIR}
           ${CMAKE_CURRENT_BINARY_DIR}/mpi_check ${SEPDYN_MPI_PYTHON})
  set_tests_properties(sweep_over_mpi PROPERTIES PASS_REGULAR_EXPRESSION "mpi OK" TIMEOUT 300)
endif()

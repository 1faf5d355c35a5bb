file(GLOB_RECURSE SEPDYN_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.yaml)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_examples.cmake
  DEPENDS ${SEPDYN_EXAMPLES} ${PROJECT_SOURCE_DIR}/cmake/embed_examples.cmake
  COMMENT "Embedding the example scenarios")
add_executable(sepdyn_cli main.cpp heap_pages.cpp command_support.cpp run_command.cpp compare_command.cpp
  analyze_command.cpp sweep_command.cpp report_command.cpp study_command.cpp ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp)
set_target_properties(sepdyn_cli PROPERTIES OUTPUT_NAME sepdyn)
target_include_directories(sepdyn_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sepdyn_cli PRIVATE sepdyn_standalone sepdyn_options CLI11::CLI11)
target_compile_definitions(sepdyn_cli PRIVATE SEPDYN_VERSION_TEXT="${PROJECT_VERSION}")
# sweeps over MPI ranks (OpenMPI), when found; on by default (SEPDYN_MPI). The MPI calls are a
# plugin beside the executable, loaded only by a sweep started as ranks (mpi_transport.hpp)
if(SEPDYN_MPI_BUILT)
  add_library(sepdyn_mpi MODULE mpi_transport_plugin.cpp)
  target_link_libraries(sepdyn_mpi PRIVATE MPI::MPI_CXX sepdyn_options)
  set_target_properties(sepdyn_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  target_sources(sepdyn_cli PRIVATE mpi_sweep.cpp mpi_transport_loader.cpp)
  target_compile_definitions(sepdyn_cli PRIVATE SEPDYN_WITH_MPI)
  target_link_libraries(sepdyn_cli PRIVATE TBB::tbb ${CMAKE_DL_LIBS})
  add_dependencies(sepdyn_cli sepdyn_mpi)
endif()

# the report's charting library comes from the npm registry (web/package.json, pinned in
# web/package-lock.json) and is bundled into the binary
set(SEPDYN_WEB ${PROJECT_SOURCE_DIR}/web)
set(UPLOT_DIST ${SEPDYN_WEB}/node_modules/uplot/dist)
if(NOT EXISTS ${UPLOT_DIST}/uPlot.iife.min.js)
  find_program(NPM npm)
  if(NOT NPM)
    message(FATAL_ERROR "npm is needed once to fetch uPlot for report.html (apt-get install npm)")
  endif()
  execute_process(COMMAND ${NPM} ci --no-audit --no-fund WORKING_DIRECTORY ${SEPDYN_WEB}
                  RESULT_VARIABLE npm_result)
  if(NOT npm_result EQUAL 0)
    message(FATAL_ERROR "npm ci in ${SEPDYN_WEB} failed (${npm_result})")
  endif()
endif()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${SEPDYN_WEB}/report.html -DSWEEP_TEMPLATE=${SEPDYN_WEB}/sweep.html
          -DUPLOT_JS=${UPLOT_DIST}/uPlot.iife.min.js -DUPLOT_CSS=${UPLOT_DIST}/uPlot.min.css
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${SEPDYN_WEB}/report.html ${SEPDYN_WEB}/sweep.html ${UPLOT_DIST}/uPlot.iife.min.js ${UPLOT_DIST}/uPlot.min.css
          ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding the report template and uPlot")

add_library(sepdyn_objects OBJECT
  common/error.cpp
  model/motion_profile.cpp
  model/model.cpp
  model/paper_biped.cpp
  model/human.cpp
  model/skateboard.cpp
  model/floating_board.cpp
  model/springboard.cpp
  model/sea_spectrum.cpp
  model/random_harmonics.cpp
  model/band_noise.cpp
  dynamics/data.cpp
  dynamics/kinematics.cpp
  dynamics/dynamics.cpp
  contact/contact.cpp
  contact/constrained_dynamics.cpp
  contact/schur_solve.cpp
  contact/mode_checks.cpp
  contact/impact.cpp
  contact/out_of_plane.cpp
  control/controller.cpp
  control/ankle.cpp
  control/sensor_noise.cpp
  control/sensory.cpp
  sim/system.cpp
  sim/integrator.cpp
  sim/vector_ops.cpp
  sim/dense_lu_solver.cpp
  sim/difference_jacobian.cpp
  sim/cvode_integrator.cpp
  sim/arkode_integrator.cpp
  sim/rk4_integrator.cpp
  sim/odeint_integrator.cpp
  sim/trajectory.cpp
  sim/samples.cpp
  sim/simulate.cpp
  sim/state_history.cpp
  sim/paper_cases.cpp
  sim/initial_state.cpp
  sim/mode_switching.cpp
  io/csv.cpp
  io/yaml_reader.cpp
  io/profile_reader.cpp
  io/scenario_reader.cpp
  io/scenario_build.cpp
  io/scenario_file.cpp
  io/run_metrics.cpp
  io/summary.cpp
  io/strategy.cpp
  io/report.cpp
  io/report_animation.cpp
  io/sweep_report.cpp
  io/page_template.cpp
  io/overlay_report.cpp
  io/study_file.cpp
  io/run_outputs.cpp
  analysis/minimal_chart.cpp
  analysis/equilibrium.cpp
  analysis/linearization.cpp
  analysis/stability.cpp
  analysis/floquet.cpp
  analysis/lqr.cpp
  analysis/slicot.cpp
  analysis/lyapunov.cpp
  analysis/basin.cpp
  analysis/parameter_axis.cpp
  analysis/stability_along.cpp
  analysis/delay_stability.cpp
  analysis/stability_chart.cpp
  analysis/random_axis.cpp
  analysis/motion_sickness.cpp
  io/ergonomics.cpp
  io/analysis_json.cpp
  io/scenario_analysis.cpp
  study/reduction.cpp
  study/sweep.cpp
  study/sweep_csv.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
)
set(SEPDYN_SHARED_DEPS SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared SUNDIALS::sunnonlinsolfixedpoint_shared yaml-cpp
    PkgConfig::MUPARSER ${SLICOT_LIBRARY} TBB::tbb)
target_include_directories(sepdyn_objects PUBLIC ${PROJECT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(sepdyn_objects PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                     PRIVATE sepdyn_options Boost::headers ${SEPDYN_SHARED_DEPS})

# The library, twice from the same objects: `sepdyn` with the shared libraries (the tests, the
# benchmarks, the Python module) and `sepdyn_standalone` for the executable, with the C and
# Fortran libraries that have Debian static archives (SUNDIALS, yaml-cpp, SLICOT, LAPACK, BLAS,
# gfortran) linked in: fewer objects for the loader to map and bind, and direct calls into the
# solvers (bench/RESULTS.md has the times). The C++ libraries (oneTBB, muparser) stay shared, and
# so does libstdc++, which they need anyway.
function(sepdyn_library name)
  add_library(${name} STATIC $<TARGET_OBJECTS:sepdyn_objects>)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                PRIVATE sepdyn_options ${ARGN})
endfunction()
sepdyn_library(sepdyn ${SEPDYN_SHARED_DEPS})

set(SEPDYN_STANDALONE_DEPS ${SEPDYN_SHARED_DEPS})
if(SEPDYN_STATIC_DEPS AND NOT SEPDYN_SANITIZE)
  find_library(YAML_CPP_ARCHIVE NAMES libyaml-cpp.a)
  find_library(SLICOT_ARCHIVE NAMES libslicot.a)
  find_library(LAPACK_ARCHIVE NAMES liblapack.a)
  find_library(BLAS_ARCHIVE NAMES libblas.a)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libgfortran.a
                  OUTPUT_VARIABLE GFORTRAN_ARCHIVE OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libquadmath.a
                  OUTPUT_VARIABLE QUADMATH_ARCHIVE OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(TARGET SUNDIALS::cvode_static AND YAML_CPP_ARCHIVE AND SLICOT_ARCHIVE AND LAPACK_ARCHIVE
     AND BLAS_ARCHIVE)
    # gfortran's archive comes with gfortran (not a dependency of ours): else its shared library
    set(fortran gfortran quadmath)
    if(IS_ABSOLUTE "${GFORTRAN_ARCHIVE}" AND IS_ABSOLUTE "${QUADMATH_ARCHIVE}")
      set(fortran ${GFORTRAN_ARCHIVE} ${QUADMATH_ARCHIVE})
    endif()
    set(SEPDYN_STANDALONE_DEPS
        SUNDIALS::cvode_static SUNDIALS::arkode_static SUNDIALS::nvecserial_static
        SUNDIALS::sunmatrixdense_static SUNDIALS::sunnonlinsolfixedpoint_static ${YAML_CPP_ARCHIVE}
        PkgConfig::MUPARSER ${SLICOT_ARCHIVE} ${LAPACK_ARCHIVE} ${BLAS_ARCHIVE} ${fortran} m
        TBB::tbb)
  else()
    message(STATUS "static archives of SUNDIALS, yaml-cpp, SLICOT, LAPACK or BLAS not found: "
                   "the executable links their shared libraries")
  endif()
endif()
sepdyn_library(sepdyn_standalone ${SEPDYN_STANDALONE_DEPS})

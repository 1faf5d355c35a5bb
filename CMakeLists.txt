cmake_minimum_required(VERSION 3.20)
project(sepdyn VERSION 0.1.0 LANGUAGES CXX)

option(SEPDYN_WERROR "Treat warnings as errors on project code" ON)
option(SEPDYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEPDYN_NAN_INIT "Initialise Eigen matrices with NaN (catches reads of unset entries)" OFF)
option(SEPDYN_BUILD_TESTS "Build the test suite" ON)
option(SEPDYN_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SEPDYN_PYTHON "Build the Python package (pybind11, Debian's /usr/bin/python3) when found" ON)
option(SEPDYN_MPI "Build sweeps over MPI ranks (OpenMPI) when found" ON)
option(SEPDYN_STATIC_DEPS "Link the executable with the static archives of its C and Fortran libraries" ON)
option(SEPDYN_FUZZ "Build the libFuzzer target fuzz/scenario_fuzzer (clang; implies SEPDYN_SANITIZE)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)  # oneTBB: the sweep's worker pool
# header-only: Odeint (the odeint-dopri5 integrator) and Math (its event location)
find_package(Boost 1.74 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
# SLICOT (Fortran) solves the Riccati and Lyapunov equations; its shared library brings LAPACK
find_library(SLICOT_LIBRARY NAMES slicot REQUIRED)

# warnings, sanitizers and Eigen settings for project targets only
add_library(sepdyn_options INTERFACE)
target_compile_options(sepdyn_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                -Wno-sign-conversion -Wimplicit-fallthrough -Wvla
                                                # designated initializers omit defaulted fields on purpose
                                                -Wno-missing-field-initializers)
if(SEPDYN_WERROR)
  target_compile_options(sepdyn_options INTERFACE -Werror)
endif()
if(SEPDYN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEPDYN_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(SEPDYN_SANITIZE ON)
  # coverage for the fuzzer on all project code; the sanitizer runtimes supply the hooks in
  # every other binary (the tests then run instrumented, which is what CI's clang half wants)
  target_compile_options(sepdyn_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(SEPDYN_SANITIZE)
  # float-cast-overflow is named because GCC's `undefined` group leaves it out: a double too
  # large for its integer is undefined behaviour that neither compiler reports otherwise
  set(sanitizers -fsanitize=address,undefined,float-cast-overflow)
  target_compile_options(sepdyn_options INTERFACE ${sanitizers} -fno-sanitize-recover=all
                                                  -fno-omit-frame-pointer)
  target_link_options(sepdyn_options INTERFACE ${sanitizers})
endif()
if(SEPDYN_NAN_INIT)
  target_compile_definitions(sepdyn_options INTERFACE EIGEN_INITIALIZE_MATRICES_BY_NAN)
endif()

# the Python package, with Debian's interpreter (the python3 first on PATH may lack NumPy); not
# under the sanitizers, whose runtimes would have to be preloaded into the interpreter
set(SEPDYN_PYTHON_BUILT OFF)
if(SEPDYN_PYTHON AND NOT SEPDYN_SANITIZE)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the package is built for")
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python COMPONENTS Interpreter Development.Module QUIET)
  find_package(pybind11 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    set(SEPDYN_PYTHON_BUILT ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static library goes into a Python module
  else()
    message(STATUS "pybind11 or the Python headers not found: the Python package is not built "
                   "(apt-get install pybind11-dev python3-dev python3-numpy)")
  endif()
endif()

# MPI sweeps; not under the sanitizers (OpenMPI's own allocations would be reported as leaks)
set(SEPDYN_MPI_BUILT OFF)
if(SEPDYN_MPI AND NOT SEPDYN_SANITIZE)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(SEPDYN_MPI_BUILT ON)
  else()
    message(STATUS "OpenMPI not found: sweeps run on one machine only "
                   "(apt-get install libopenmpi-dev openmpi-bin)")
  endif()
endif()

add_subdirectory(src)
add_subdirectory(apps/sepdyn)
if(SEPDYN_PYTHON_BUILT)
  add_subdirectory(python)
endif()
add_subdirectory(fuzz)

if(SEPDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEPDYN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# FCM suspensions for LAMMPS: the numerics core (src/core), the LAMMPS plugin (src/lammps), tests.
cmake_minimum_required(VERSION 3.16)
project(fcm VERSION 0.1 LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Build out of source: cmake -S . -B build")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (its top level, holding src/)")
set(LAMMPS_BINARY_DIR "" CACHE PATH "LAMMPS build folder holding lmp and liblammps.so (for build/lmp)")
option(FCM_BUILD_PLUGIN "Build fcmplugin.so (needs LAMMPS_SOURCE_DIR)" ON)
option(FCM_BUILD_TESTS "Build the tests" ON)
option(FCM_NATIVE "Compile the numerics core for this machine's CPU (-march=native)" ON)

set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_library(FFTW3_MPI_LIBRARY fftw3_mpi HINTS ${FFTW3_LIBRARY_DIRS} REQUIRED)
# threads inside a rank: OpenMP in the core, and FFTW's OpenMP plans (the same thread pool)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_library(FFTW3_OMP_LIBRARY fftw3_omp HINTS ${FFTW3_LIBRARY_DIRS} REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(src/core)
if(FCM_BUILD_PLUGIN)
  if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammps.h")
    message(FATAL_ERROR "LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' is not a LAMMPS tree; run "
                        "tools/setup.sh, or pass -D LAMMPS_SOURCE_DIR=/path/to/lammps, or "
                        "-D FCM_BUILD_PLUGIN=off for the core alone")
  endif()
  add_subdirectory(src/lammps)
endif()

option(FCM_BUILD_BENCH "Build the benchmarks in bench/" ON)
if(FCM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

add_subdirectory(tools)    # table generators (fcm_resistance_table)
if(FCM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

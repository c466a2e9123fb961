cmake_minimum_required(VERSION 3.25)
project(seareq VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Dynamic requirements of series-elastic actuators for running legs")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEAREQ_WERROR "Treat compiler warnings as errors" OFF)
option(SEAREQ_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SEAREQ_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(SEAREQ_PYTHON "AUTO" CACHE STRING
    "Build the Python module (python/): ON, OFF, or AUTO (when Python 3 and pybind11 are found)")
set_property(CACHE SEAREQ_PYTHON PROPERTY STRINGS AUTO ON OFF)
# Unity builds: each target's sources compiled in batches of UNITY_BUILD_BATCH_SIZE (8) files, so the headers
# every file includes (Eigen, Boost.Odeint, CLI11, nlohmann-json, GoogleTest) are parsed, instantiated and
# optimised once per batch instead of once per file. A clean build takes a fraction of the CPU (the commands
# of apps/: 253 s of clang asan CPU as single files, 63 s as one batch). An edit then recompiles its batch,
# which ccache users feel more than they gain, so the default is off when ccache is the compiler launcher.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(seareq_unity_default OFF)
else()
  set(seareq_unity_default ON)
endif()
option(SEAREQ_UNITY "Compile each target's sources in batches (CMake unity builds)" ${seareq_unity_default})
set(CMAKE_UNITY_BUILD ${SEAREQ_UNITY})
option(SEAREQ_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; the fuzz preset)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED CONFIG)  # header-only: Odeint, Math
find_package(TBB REQUIRED CONFIG)
find_package(tomlplusplus REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(urdfdom REQUIRED CONFIG)  # io/urdf.cpp: [robot] urdf
find_package(SQLite3 REQUIRED)  # io/journal.cpp: the resume journal of `seareq run`
# MPI (OpenMPI from Debian): `mpirun -n K seareq run` splits every stage's trials across the ranks
# (study/ranks.cpp). On by default when MPI is found; the binary then still runs alone without mpirun.
# Only MPI's C API is used (from C++: the CXX component, without the deprecated C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "seareq uses MPI's C API")
find_package(MPI COMPONENTS CXX QUIET)
option(SEAREQ_MPI "Build with MPI (mpirun -n K seareq run|converge|check)" ${MPI_CXX_FOUND})
if(SEAREQ_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "SEAREQ_MPI is ON but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
endif()

include(cmake/SeareqLayer.cmake)
include(cmake/SeareqPython.cmake)  # before the layers: with the module, they are built position-independent

# The source revision for manifest.json, taken at configure time ("unknown" outside a git checkout).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                OUTPUT_VARIABLE seareq_git_revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE seareq_git_result)
if(NOT seareq_git_result EQUAL 0 OR seareq_git_revision STREQUAL "")
  set(seareq_git_revision "unknown")
endif()

# The layers of docs/method.md §8, in dependency order: each links only the ones above it.
add_subdirectory(src)
add_subdirectory(apps)

if(SEAREQ_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
if(SEAREQ_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
if(SEAREQ_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
  add_subdirectory(bench)
endif()
if(SEAREQ_PYTHON_ENABLED)
  add_subdirectory(python)
endif()

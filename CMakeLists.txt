cmake_minimum_required(VERSION 3.25)
project(asmplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ASMPLAN_WERROR "Treat warnings as errors (on in CI)" OFF)
option(ASMPLAN_BENCHMARKS "Build the benchmarks" ON)
# The cluster build (issue 13): on by default where MPI is installed (make deps installs OpenMPI),
# so CI runs the mpirun tests; -DASMPLAN_MPI=OFF builds the one-process jobs (parallel/).
# Only MPI's C API is used, from C++ (MPI's CXX component without the old C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI QUIET COMPONENTS CXX)
option(ASMPLAN_MPI "Distribute trials and motion plans over MPI ranks (mpirun, srun)" ${MPI_CXX_FOUND})
if(ASMPLAN_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(CGAL REQUIRED)
# STEP input (geometry/step_*.cpp) and the STEP dataset generator; Visualization only because
# TKXCAF's imported target names TKV3d and TKService.
find_package(OpenCASCADE REQUIRED COMPONENTS FoundationClasses ModelingData ModelingAlgorithms Visualization
  ApplicationFramework DataExchange)
find_package(NLopt REQUIRED)
find_package(GTest REQUIRED)

add_library(asmplan_warnings INTERFACE)
target_compile_options(asmplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(ASMPLAN_WERROR)
  target_compile_options(asmplan_warnings INTERFACE -Werror)
endif()

# The tool version written into every output file (DESIGN: conventions).
add_compile_definitions(ASMPLAN_VERSION="${PROJECT_VERSION}")

add_subdirectory(parallel)
add_subdirectory(geometry)
add_subdirectory(relations)
add_subdirectory(motion)
add_subdirectory(sequencing)
add_subdirectory(apps)
add_subdirectory(datasets)

enable_testing()
add_subdirectory(tests)

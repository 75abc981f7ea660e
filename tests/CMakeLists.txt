include(GoogleTest)

# One GoogleTest executable per module folder; every tests/<module>/*_test.cpp belongs to it
# (tests/sequencing/moea/ gives sequencing_moea_tests).
function(asmplan_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" name ${module})
  add_executable(${name}_tests ${sources})
  target_link_libraries(${name}_tests PRIVATE ${ARGN} GTest::gtest_main GTest::gmock asmplan_warnings)
  target_compile_definitions(${name}_tests PRIVATE
    ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ASMPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

asmplan_module_tests(geometry asmplan_geometry asmplan_datasets nlohmann_json::nlohmann_json TBB::tbb)
asmplan_module_tests(relations asmplan_relations asmplan_geometry asmplan_datasets nlohmann_json::nlohmann_json TBB::tbb)
asmplan_module_tests(parallel asmplan_parallel)
asmplan_module_tests(sequencing asmplan_sequencing asmplan_relations_model TBB::tbb)
# The optimiser core is tested alone: linking asmplan_moea only shows it needs nothing of assembly.
asmplan_module_tests(sequencing/moea asmplan_moea)
# apps tests also link the report library: its renderer, plots and page are tested in-process.
asmplan_module_tests(apps asmplan_cli asmplan_report TBB::tbb)
if(TARGET asmplan_cli_product)
  target_link_libraries(apps_tests PRIVATE asmplan_cli_product)  # inputs_test: what rank 0 broadcasts
endif()
if(TARGET asmplan_motion)
  # asmplan_sequencing: the Algorithm 2 oracle test runs the optimiser on a computed motion section.
  asmplan_module_tests(motion asmplan_motion asmplan_sequencing asmplan_relations asmplan_geometry asmplan_datasets
    nlohmann_json::nlohmann_json TBB::tbb)
  add_dependencies(motion_tests asmplan_generated_datasets)
  # The collision world against FCL (Debian libfcl-dev), a test-only dependency (issue 8).
  find_package(fcl REQUIRED)
  asmplan_module_tests(motion/fcl asmplan_motion asmplan_geometry fcl TBB::tbb)
  add_dependencies(motion_fcl_tests asmplan_generated_datasets)
endif()

# Tests read the generated datasets (build/datasets) and run the built tools.
add_dependencies(geometry_tests asmplan_generated_datasets)
add_dependencies(relations_tests asmplan_generated_datasets)
add_dependencies(apps_tests asm-relations asm-sequence asm-report asmplan_generated_datasets)
if(TARGET asm-motion)
  add_dependencies(apps_tests asm-motion asm-plan)
endif()
add_dependencies(sequencing_tests asm-sequence)

# The tools under mpirun (issue 13): only in the MPI build; mpirun runs as root with
# --allow-run-as-root (CI).
if(ASMPLAN_MPI AND TARGET asm-motion)
  add_executable(apps_mpi_tests apps/mpi_ranks.cpp)
  target_link_libraries(apps_mpi_tests PRIVATE GTest::gtest_main GTest::gmock asmplan_warnings)
  target_compile_definitions(apps_mpi_tests PRIVATE ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ASMPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}" ASMPLAN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  target_include_directories(apps_mpi_tests PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(apps_mpi_tests asm-sequence asm-motion asm-plan asm-relations asmplan_generated_datasets)
  gtest_discover_tests(apps_mpi_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()  # sequence_cli_oracle_test runs the built tool

if(ASMPLAN_BENCHMARKS)
  add_subdirectory(bench)
endif()

# libFuzzer targets of the input readers (tests/fuzz, issue 12): built by Debian's clang++ as a
# separate project (libFuzzer needs clang; the rest builds with g++), one ctest each, fuzzing for
# ASMPLAN_FUZZ_SECONDS (environment, default 8 s per target) from the project's own files.
find_program(ASMPLAN_CLANGXX NAMES clang++ clang++-14)
if(ASMPLAN_CLANGXX)
  include(ExternalProject)
  ExternalProject_Add(asmplan_fuzz
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
    BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/fuzz/build
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${ASMPLAN_CLANGXX} -DCMAKE_BUILD_TYPE=Release
      -DASMPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE_PROGRAM}
    BUILD_ALWAYS ON  # the readers' sources live outside the sub-project: let its ninja decide
    INSTALL_COMMAND "")
  # Seeds: the hand-made meshes of tests/fuzz/seeds, the repository's manifests and relations.json.
  set(fuzz_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz/seeds)
  file(GLOB manifest_seeds ${PROJECT_SOURCE_DIR}/datasets/*/*.json ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/manifest/*.json)
  file(COPY ${manifest_seeds} DESTINATION ${fuzz_seeds}/manifest)
  file(GLOB relations_seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/relations/*.json)
  file(COPY ${PROJECT_SOURCE_DIR}/tests/data/chainsaw_like_relations.json ${relations_seeds} DESTINATION ${fuzz_seeds}/relations)
  set(seeds_fuzz_manifest ${fuzz_seeds}/manifest)
  set(seeds_fuzz_relations ${fuzz_seeds}/relations)
  set(seeds_fuzz_mesh_structure ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/mesh)
  set(seeds_fuzz_mesh_reader ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/mesh)
  foreach(target fuzz_manifest fuzz_relations fuzz_mesh_structure fuzz_mesh_reader)
    add_test(NAME ${target}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${CMAKE_CURRENT_BINARY_DIR}/fuzz/build/${target}
        ${CMAKE_CURRENT_BINARY_DIR}/fuzz/corpus/${target} ${seeds_${target}})
    set_tests_properties(${target} PROPERTIES TIMEOUT 300 LABELS fuzz)
  endforeach()
endif()

# Independent jobs over MPI ranks and TBB threads, and the checkpoint of a run (issue 13,
# docs/architecture.md: Beyond one machine). MPI lives in jobs_mpi.cpp only; without ASMPLAN_MPI
# jobs_local.cpp gives the same interface on one process.
set(ASMPLAN_PARALLEL_SOURCES jobs.cpp checkpoint.cpp)
if(ASMPLAN_MPI)
  list(APPEND ASMPLAN_PARALLEL_SOURCES jobs_mpi.cpp)
else()
  list(APPEND ASMPLAN_PARALLEL_SOURCES jobs_local.cpp)
endif()
add_library(asmplan_parallel STATIC ${ASMPLAN_PARALLEL_SOURCES})
target_include_directories(asmplan_parallel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asmplan_parallel PUBLIC TBB::tbb PRIVATE nlohmann_json::nlohmann_json asmplan_warnings)
if(ASMPLAN_MPI)
  target_link_libraries(asmplan_parallel PRIVATE MPI::MPI_CXX)
endif()

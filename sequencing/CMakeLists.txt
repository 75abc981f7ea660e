add_subdirectory(moea)

# The assembly problem (SPEC 4): problem, constraints, objectives, CCGI, permutation operators,
# random keys, trials, availability, plan. Optimised by asmplan_moea.
file(GLOB ASMPLAN_SEQUENCING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(asmplan_sequencing STATIC ${ASMPLAN_SEQUENCING_SOURCES})
target_include_directories(asmplan_sequencing PUBLIC ${PROJECT_SOURCE_DIR})
# Links the RelationSet model only, never CGAL (DESIGN).
target_link_libraries(asmplan_sequencing
  PUBLIC asmplan_moea asmplan_relations_model asmplan_parallel TBB::tbb
  PRIVATE asmplan_warnings)

file(GLOB ASMPLAN_SEQUENCING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(asmplan_sequencing STATIC ${ASMPLAN_SEQUENCING_SOURCES})
target_include_directories(asmplan_sequencing PUBLIC ${PROJECT_SOURCE_DIR})
# Links the RelationSet model only, never CGAL (DESIGN).
target_link_libraries(asmplan_sequencing
  PUBLIC asmplan_relations_model TBB::tbb
  PRIVATE asmplan_warnings)

# Two targets (DESIGN): the light RelationSet model and its I/O, which sequencing links, and the
# CGAL/Embree analysis that computes it from an Assembly.
set(ASMPLAN_RELATIONS_MODEL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/relation_set.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/relations_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/part_graph.cpp)
add_library(asmplan_relations_model STATIC ${ASMPLAN_RELATIONS_MODEL_SOURCES})
target_include_directories(asmplan_relations_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asmplan_relations_model
  PUBLIC Eigen3::Eigen Boost::graph nlohmann_json::nlohmann_json
  PRIVATE asmplan_warnings)

file(GLOB ASMPLAN_RELATIONS_ALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(ASMPLAN_RELATIONS_ANALYSIS_SOURCES ${ASMPLAN_RELATIONS_ALL_SOURCES})
list(REMOVE_ITEM ASMPLAN_RELATIONS_ANALYSIS_SOURCES ${ASMPLAN_RELATIONS_MODEL_SOURCES})
add_library(asmplan_relations STATIC ${ASMPLAN_RELATIONS_ANALYSIS_SOURCES})
target_link_libraries(asmplan_relations
  PUBLIC asmplan_relations_model asmplan_geometry
  PRIVATE asmplan_warnings CGAL::CGAL TBB::tbb)

file(GLOB ASMPLAN_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(asmplan_geometry STATIC ${ASMPLAN_GEOMETRY_SOURCES})
target_include_directories(asmplan_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asmplan_geometry
  PUBLIC Eigen3::Eigen
  PRIVATE asmplan_warnings assimp::assimp embree nlohmann_json::nlohmann_json TBB::tbb)

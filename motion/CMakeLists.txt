# Motion (SPEC 5): work cell, tools, collision world, arm kinematics, grasps, placements, beliefs,
# actions and planners (motion/planners/), tasks and the Algorithm 2 driver. docs/architecture.md.
# urdfdom (Debian liburdfdom-dev) reads URDF arms, in motion/urdf_arm.cpp only.
find_package(urdfdom REQUIRED)
file(GLOB_RECURSE ASMPLAN_MOTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(ASMPLAN_MOTION_SOURCES)
  add_library(asmplan_motion STATIC ${ASMPLAN_MOTION_SOURCES})
  target_include_directories(asmplan_motion PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(asmplan_motion
    PUBLIC asmplan_relations_model asmplan_geometry asmplan_parallel Eigen3::Eigen
    PRIVATE asmplan_warnings asmplan_relations embree NLopt::nlopt urdfdom::urdfdom_model nlohmann_json::nlohmann_json TBB::tbb)
endif()

# cli.cpp: what every tool shares; input_relations.cpp: relations.json read by rank 0 alone
# (apps/inputs.hpp, issue 13).
add_library(asmplan_cli STATIC ${CMAKE_CURRENT_SOURCE_DIR}/cli.cpp ${CMAKE_CURRENT_SOURCE_DIR}/input_relations.cpp)
target_include_directories(asmplan_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asmplan_cli PUBLIC CLI11::CLI11 PRIVATE asmplan_parallel asmplan_relations_model asmplan_warnings)

# The product and its cell read by rank 0 alone (apps/inputs.hpp): the tools that load a product.
if(TARGET asmplan_motion)
  add_library(asmplan_cli_product STATIC ${CMAKE_CURRENT_SOURCE_DIR}/input_product.cpp)
  target_include_directories(asmplan_cli_product PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(asmplan_cli_product PUBLIC asmplan_motion asmplan_geometry PRIVATE asmplan_parallel asmplan_warnings)
endif()

add_executable(asm-relations asm_relations.cpp)
target_link_libraries(asm-relations PRIVATE asmplan_cli asmplan_relations asmplan_geometry
  nlohmann_json::nlohmann_json asmplan_warnings TBB::tbb)

add_executable(asm-sequence asm_sequence.cpp)
target_link_libraries(asm-sequence PRIVATE asmplan_cli asmplan_sequencing asmplan_parallel asmplan_relations_model
  nlohmann_json::nlohmann_json asmplan_warnings TBB::tbb)

# asm-motion: one main and one file per subcommand (apps/motion_commands.hpp).
if(TARGET asmplan_motion)
  add_executable(asm-motion asm_motion.cpp motion_grasps.cpp motion_plan.cpp motion_data.cpp motion_compare.cpp)
  target_link_libraries(asm-motion PRIVATE asmplan_cli asmplan_cli_product asmplan_motion asmplan_sequencing asmplan_relations_model asmplan_geometry
    nlohmann_json::nlohmann_json asmplan_warnings TBB::tbb)
endif()

# The plan report (issue 11): the page builder library (apps/report/) and asm-report. three.js,
# its GLTFLoader and OrbitControls (Debian libjs-three, UMD builds that extend the global THREE)
# are inlined into the page; viewer_assets.cpp embeds them at build time (.incbin), so the tool
# needs no files at run time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc libcgraph)
set(ASMPLAN_THREE_DIR /usr/share/javascript/three CACHE PATH "Debian libjs-three's folder")
set(ASMPLAN_THREE_FILES ${ASMPLAN_THREE_DIR}/build/three.min.js ${ASMPLAN_THREE_DIR}/examples/js/loaders/GLTFLoader.js
  ${ASMPLAN_THREE_DIR}/examples/js/controls/OrbitControls.js)
foreach(file IN LISTS ASMPLAN_THREE_FILES)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} not found: install libjs-three (make deps)")
  endif()
endforeach()
file(GLOB ASMPLAN_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
add_library(asmplan_report STATIC ${ASMPLAN_REPORT_SOURCES})
target_include_directories(asmplan_report PUBLIC ${PROJECT_SOURCE_DIR})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/report/viewer_assets.cpp PROPERTIES
  OBJECT_DEPENDS "${ASMPLAN_THREE_FILES}")
target_compile_definitions(asmplan_report PRIVATE ASMPLAN_THREE_DIR="${ASMPLAN_THREE_DIR}")
target_link_libraries(asmplan_report PUBLIC asmplan_geometry asmplan_relations_model nlohmann_json::nlohmann_json
  PRIVATE asmplan_cli PkgConfig::GVC assimp::assimp TBB::tbb asmplan_warnings)

add_executable(asm-report asm_report.cpp)
target_link_libraries(asm-report PRIVATE asmplan_cli asmplan_report asmplan_warnings)

# asm-plan (issue 10): relations, Algorithm 2 and the optimised order in one run.
if(TARGET asmplan_motion)
  add_executable(asm-plan asm_plan.cpp)
  target_link_libraries(asm-plan PRIVATE asmplan_cli asmplan_cli_product asmplan_report asmplan_motion asmplan_sequencing asmplan_relations
    asmplan_relations_model asmplan_geometry nlohmann_json::nlohmann_json asmplan_warnings TBB::tbb)
endif()

# Benchmarks (make bench); each bench_*.cpp is one Google Benchmark program.
find_package(benchmark REQUIRED)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh ${CMAKE_CURRENT_BINARY_DIR}/run_benchmarks.sh COPYONLY)

# Ray throughput: RayScene (Embree) vs CGAL AABB_tree on the same rays (docs/performance.md: rays).
add_executable(bench_rays bench_rays.cpp)
target_link_libraries(bench_rays PRIVATE asmplan_geometry benchmark::benchmark CGAL::CGAL TBB::tbb asmplan_warnings)

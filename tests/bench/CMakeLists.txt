# Benchmarks (make bench); each bench_*.cpp is one Google Benchmark program.
find_package(benchmark REQUIRED)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh ${CMAKE_CURRENT_BINARY_DIR}/run_benchmarks.sh COPYONLY)

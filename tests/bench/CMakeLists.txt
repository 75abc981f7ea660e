# Benchmarks (make bench); each bench_*.cpp is one Google Benchmark program.
find_package(benchmark REQUIRED)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh ${CMAKE_CURRENT_BINARY_DIR}/run_benchmarks.sh COPYONLY)

# Ray throughput: RayScene (Embree) vs CGAL AABB_tree on the same rays (docs/performance.md: rays).
add_executable(bench_rays bench_rays.cpp)
target_link_libraries(bench_rays PRIVATE asmplan_geometry benchmark::benchmark CGAL::CGAL TBB::tbb asmplan_warnings)
# The chainsaw cases replay the removal sweep's rays on the generated dataset.
target_compile_definitions(bench_rays PRIVATE ASMPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(bench_rays asmplan_generated_datasets)

# NSGA-III on DTLZ1-4 against Deb & Jain 2014 Table III (docs/performance.md: moea).
add_executable(bench_dtlz bench_dtlz.cpp)
target_link_libraries(bench_dtlz PRIVATE asmplan_moea benchmark::benchmark TBB::tbb asmplan_warnings)

# asm-sequence: time per trial against pagmo2's nsga2, the 1000 x 500 run, available-rate table
# (docs/performance.md: sequencing). pagmo is linked into this benchmark only.
find_package(pagmo REQUIRED)
add_executable(bench_sequence bench_sequence.cpp)
target_link_libraries(bench_sequence PRIVATE asmplan_sequencing asmplan_relations asmplan_geometry Pagmo::pagmo
  benchmark::benchmark TBB::tbb asmplan_warnings)
target_compile_definitions(bench_sequence PRIVATE ASMPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(bench_sequence asmplan_generated_datasets)

# asm-relations time per stage on the chainsaw and chainsaw_fine (docs/performance.md: relations);
# reads the datasets asm-datasets generates into the build tree.
add_executable(bench_relations bench_relations.cpp)
target_link_libraries(bench_relations PRIVATE asmplan_relations asmplan_geometry benchmark::benchmark TBB::tbb
  asmplan_warnings)
target_compile_definitions(bench_relations PRIVATE ASMPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(bench_relations asmplan_generated_datasets)

# bench-quick: every benchmark program once in a quick mode as part of `ctest` (so `make test` and
# .ci/run), so that each program's own checks (exit status 1 when a claim of docs/performance.md
# fails: hit counts, speed-ups against the alternative, the 2x IGD gate, per-trial time against
# pagmo) keep the documented figures honest. Run alone (RUN_SERIAL): their ratios are timed.
# `ctest -L bench-quick` runs just these; `make bench` is the full measurement.
add_test(NAME bench_quick.rays COMMAND bench_rays --benchmark_min_time=0.05)
add_test(NAME bench_quick.dtlz COMMAND bench_dtlz)
add_test(NAME bench_quick.sequence COMMAND bench_sequence --quick)
add_test(NAME bench_quick.relations COMMAND bench_relations --benchmark_min_time=0.05)
set_tests_properties(bench_quick.rays bench_quick.dtlz bench_quick.sequence bench_quick.relations
  PROPERTIES LABELS bench-quick RUN_SERIAL TRUE TIMEOUT 900)

# Arm reachability: IK time per pose (median, success rate) for NLopt's LBFGS, SLSQP and MMA on
# the same 1000 Panda poses, unreachable-pose cost, FK + Jacobian (docs/performance.md: arm).
# Quick mode: every case once (about 4 s, the three algorithms on the 1000 poses); its checks are
# the success rates and the LBFGS-over-SLSQP ranking the doc states.
if(TARGET asmplan_motion)
  add_executable(bench_arm bench_arm.cpp)
  target_link_libraries(bench_arm PRIVATE asmplan_motion benchmark::benchmark asmplan_warnings)
  add_test(NAME bench_quick.arm COMMAND bench_arm --benchmark_min_time=0.05)
  set_tests_properties(bench_quick.arm PROPERTIES LABELS bench-quick RUN_SERIAL TRUE TIMEOUT 900)

  # The collision world against FCL (discrete and swept, same poses) and the chainsaw's grasps on
  # 2 threads (docs/performance.md: motion). FCL is linked into this benchmark and its test only.
  find_package(fcl REQUIRED)
  add_executable(bench_motion bench_motion.cpp)
  target_link_libraries(bench_motion PRIVATE asmplan_motion asmplan_geometry fcl benchmark::benchmark TBB::tbb
    asmplan_warnings)
  target_compile_definitions(bench_motion PRIVATE ASMPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(bench_motion asmplan_generated_datasets)
  add_test(NAME bench_quick.motion COMMAND bench_motion --benchmark_min_time=0.05)
  set_tests_properties(bench_quick.motion PROPERTIES LABELS bench-quick RUN_SERIAL TRUE TIMEOUT 900)
endif()

# Planners: our RRT-Connect against OMPL's RRTConnect with FCL validity on the same tasks, 20 seeds
# each (docs/performance.md: planners). OMPL (libompl-dev) and FCL (libfcl-dev) in this bench only.
if(TARGET asmplan_motion)
  # OMPL's config lists Boost libraries the package does not install (libboost-filesystem-dev);
  # libompl.so names its own dependencies, so link it alone.
  find_package(ompl REQUIRED)
  find_library(ASMPLAN_OMPL_LIBRARY NAMES ompl REQUIRED)
  find_package(fcl REQUIRED)
  add_executable(bench_planners bench_planners.cpp)
  target_include_directories(bench_planners SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
  target_link_libraries(bench_planners PRIVATE asmplan_motion asmplan_geometry asmplan_datasets ${ASMPLAN_OMPL_LIBRARY} fcl
    benchmark::benchmark asmplan_warnings)
  target_compile_definitions(bench_planners PRIVATE ASMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The report's pictures of the chainsaw, < 2 s on 2 cores (docs/performance.md: report); in
# bench-quick, it fails its exit status when the claim does not hold.
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE asmplan_report asmplan_sequencing asmplan_relations asmplan_geometry
  benchmark::benchmark TBB::tbb asmplan_warnings)
target_compile_definitions(bench_render PRIVATE ASMPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(bench_render asmplan_generated_datasets)
add_test(NAME bench_quick.render COMMAND bench_render --benchmark_min_time=0.05)
set_tests_properties(bench_quick.render PROPERTIES LABELS bench-quick RUN_SERIAL TRUE TIMEOUT 900)

# asm-plan of a generated 40-part product under mpirun, 2 ranks x 1 thread against 1 rank x 1
# thread (docs/performance.md: Beyond one machine); in `make bench` only (minutes of planning).
if(ASMPLAN_MPI AND TARGET asm-plan)
  add_executable(bench_mpi bench_mpi.cpp)
  target_include_directories(bench_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench_mpi PRIVATE benchmark::benchmark asmplan_warnings)
  target_compile_definitions(bench_mpi PRIVATE ASMPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}" ASMPLAN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(bench_mpi asm-plan)
endif()

find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(KDL REQUIRED IMPORTED_TARGET orocos-kdl)

# Arm IK against KDL's ChainIkSolverPos_LMA on the same chain and targets.
add_executable(ik_bench ik_bench.cpp)
target_link_libraries(ik_bench PRIVATE prehend::engine benchmark::benchmark PkgConfig::KDL)

# A short run under ctest checks that the benchmark still works (its figures
# are read from a full run: see docs/performance.md).
add_test(NAME bench.ik_smoke COMMAND ik_bench --targets=200 --benchmark_min_time=0.01)
set_tests_properties(bench.ik_smoke PROPERTIES PASS_REGULAR_EXPRESSION "prehend/KDL speed ratio")

# One collision pass, two hands against the kitchen scene.
add_executable(collision_bench collision_bench.cpp)
pkg_check_modules(BULLETCOLL REQUIRED IMPORTED_TARGET bullet-float64)
target_link_libraries(collision_bench PRIVATE prehend::plans benchmark::benchmark PkgConfig::BULLETCOLL)
target_compile_definitions(collision_bench PRIVATE PREHEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench.collision_smoke COMMAND collision_bench --benchmark_min_time=0.01)
set_tests_properties(bench.collision_smoke PROPERTIES PASS_REGULAR_EXPRESSION "BM_CollisionPass_TwoHands")

# The take-the-glass plan, simulated without output.
add_executable(plan_bench plan_bench.cpp)
target_link_libraries(plan_bench PRIVATE prehend::plans benchmark::benchmark)
target_compile_definitions(plan_bench PRIVATE PREHEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench.plan_smoke COMMAND plan_bench --benchmark_min_time=0.01)
set_tests_properties(bench.plan_smoke PROPERTIES PASS_REGULAR_EXPRESSION "BM_TakeGlass")

# Grasp quality: epsilon and volume.
add_executable(quality_bench quality_bench.cpp)
target_link_libraries(quality_bench PRIVATE prehend::engine benchmark::benchmark)
add_test(NAME bench.quality_smoke COMMAND quality_bench --benchmark_min_time=0.01 --benchmark_filter=/4$)
set_tests_properties(bench.quality_smoke PROPERTIES PASS_REGULAR_EXPRESSION "BM_EpsilonAndVolume")

# Rendering (1280x720, the skinned human) and exporting (60 s at 120 Hz).
add_executable(output_bench output_bench.cpp)
target_link_libraries(output_bench PRIVATE prehend::plans benchmark::benchmark)
target_compile_definitions(output_bench PRIVATE PREHEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench.output_smoke COMMAND output_bench --benchmark_min_time=0.01 --benchmark_filter=BM_Render/msaa:0/png:0)
set_tests_properties(bench.output_smoke PROPERTIES PASS_REGULAR_EXPRESSION "BM_Render")

# Sweeps: hand sizes x products on both cores.
add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE prehend::plans benchmark::benchmark)
add_test(NAME bench.sweep_smoke COMMAND sweep_bench --benchmark_filter=BM_Sweep/2/)
set_tests_properties(bench.sweep_smoke PROPERTIES PASS_REGULAR_EXPRESSION "BM_Sweep/2")

# Grasp posture generation from point pairs plus its evaluation.
add_executable(posture_bench posture_bench.cpp)
target_link_libraries(posture_bench PRIVATE prehend::plans benchmark::benchmark)
target_compile_definitions(posture_bench PRIVATE PREHEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench.posture_smoke COMMAND posture_bench --benchmark_min_time=0.01)
set_tests_properties(bench.posture_smoke PROPERTIES PASS_REGULAR_EXPRESSION "BM_PostureAndEvaluation")

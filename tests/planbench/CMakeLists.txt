# Every OMPL planner on the paper scenes: full size.
mocapnav_test(planbench planner_benchmark_test.cpp
              FULL_SIZE "PlannerBenchmark.ThePapersPlanner*:PlannerBenchmark.LogHasOmpls*")
target_compile_definitions(planbench_tests PRIVATE MOCAPNAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(planbench_tests PRIVATE mocapnav::report)

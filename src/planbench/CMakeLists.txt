# The planners benchmarked as OMPL users expect: K seeded runs of every planner on every scene,
# OMPL benchmark logs, box plots and a report. Beside batch/: it composes scenario pieces.
mocapnav_module(planbench
    SOURCES planner_benchmark.cpp benchmark_report.cpp
    DEPS mocapnav::core mocapnav::scene mocapnav::planner mocapnav::scenario
    PRIVATE_DEPS mocapnav::segment mocapnav::motiondb mocapnav::report fmt::fmt)
target_link_libraries(mocapnav_planbench PRIVATE mocapnav_ompl)
target_compile_definitions(mocapnav_planbench PRIVATE MOCAPNAV_OMPL_VERSION="${OMPL_VERSION}")

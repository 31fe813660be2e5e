# Comparing a candidate's outputs with a baseline's (mocapnav compare): frames, scenarios and
# batches, with tolerances, for CI image regressions.
mocapnav_module(compare
    SOURCES accept.cpp flip.cpp frame_metrics.cpp noise_test.cpp tolerance.cpp scenario_checks.cpp comparison.cpp
        comparison_output.cpp frame_pairs.cpp triage_page.cpp
    DEPS mocapnav::core nlohmann_json::nlohmann_json
    PRIVATE_DEPS mocapnav::mocap mocapnav::render fmt::fmt TBB::tbb Eigen3::Eigen Boost::headers)

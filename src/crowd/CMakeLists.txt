# Many characters on one roadmap: prioritized planning in space-time, and the whole-body
# separation check of their motions.
mocapnav_module(crowd
    SOURCES timed_path.cpp space_time_table.cpp crowd_planner.cpp body_separation.cpp
    DEPS mocapnav::planner mocapnav::scene mocapnav::core Eigen3::Eigen
    PRIVATE_DEPS fmt::fmt)

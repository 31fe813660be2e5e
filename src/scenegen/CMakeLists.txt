# Generated scene families with the expectations their geometry implies, and SteerBench test
# cases imported (mocapnav scenes).
mocapnav_module(scenegen
    SOURCES scene_families.cpp steerbench_import.cpp
    DEPS mocapnav::core mocapnav::planner Eigen3::Eigen
    PRIVATE_DEPS fmt::fmt tinyxml2::tinyxml2)

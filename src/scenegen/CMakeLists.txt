# Generated scene families with the expectations their geometry implies (mocapnav scenes).
mocapnav_module(scenegen
    SOURCES scene_families.cpp
    DEPS mocapnav::core mocapnav::planner Eigen3::Eigen
    PRIVATE_DEPS fmt::fmt)

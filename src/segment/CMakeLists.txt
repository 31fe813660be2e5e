mocapnav_module(segment
    SOURCES path_segmenter.cpp
    DEPS mocapnav::planner mocapnav::motiondb
    PRIVATE_DEPS fmt::fmt)

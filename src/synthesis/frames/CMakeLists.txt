# What every controller writes (SynthFrame) and the planned path in the character's frame.
mocapnav_module(synthesis_frames
    SOURCES path_frame.cpp
    DEPS mocapnav::anim mocapnav::planner)

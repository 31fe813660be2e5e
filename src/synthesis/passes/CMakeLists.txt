# Passes over the assembled frames: transitions, pelvis smoothing, the feet's plants, and the
# arms' and feet's clearance from obstacles.
mocapnav_module(synthesis_passes
    SOURCES transitions.cpp pelvis_smoothing.cpp foot_ik.cpp obstacle_distance.cpp
            arm_turning.cpp arm_clearance.cpp self_clearance.cpp foot_clearance.cpp toe_tips.cpp
    DEPS mocapnav::synthesis_locomotion mocapnav::scene mocapnav::body)

# Gait cycles cut from the walks and runs, blended by speed and turn rate along the path.
mocapnav_module(synthesis_locomotion
    SOURCES gait_cycles.cpp locomotion_controller.cpp
    DEPS mocapnav::synthesis_frames
    PRIVATE_DEPS ${VTK_LIBRARIES})

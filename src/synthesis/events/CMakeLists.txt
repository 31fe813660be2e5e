# The jump and bend controllers: an example of the database placed over its obstacle.
mocapnav_module(synthesis_events
    SOURCES jump_controller.cpp bend_controller.cpp
    DEPS mocapnav::synthesis_locomotion mocapnav::motiondb)

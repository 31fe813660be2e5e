mocapnav_module(batch
    SOURCES data_source.cpp character.cpp pipeline.cpp plan_outputs.cpp scenario.cpp render_scenario.cpp
    DEPS mocapnav::core mocapnav::mocap mocapnav::motiondb mocapnav::scene mocapnav::planner
         mocapnav::segment mocapnav::synthesis mocapnav::render mocapnav::report
         nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt TBB::tbb)

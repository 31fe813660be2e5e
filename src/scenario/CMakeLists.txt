# One scenario end to end: plan, segment and classify, synthesize, render, and the files it
# writes. It composes the stages below it; batch/ runs many of these.
mocapnav_module(scenario
    SOURCES data_source.cpp character.cpp pipeline.cpp plan_step.cpp plan_outputs.cpp scenario.cpp
            render_scenario.cpp character_model.cpp motion_output.cpp scenario_metrics.cpp synthesis_metrics.cpp motion_figures.cpp
            db_figures.cpp ompl_log.cpp crowd_scenario.cpp crowd_render.cpp
    DEPS mocapnav::core mocapnav::mocap mocapnav::motiondb mocapnav::scene mocapnav::planner mocapnav::crowd
         mocapnav::segment mocapnav::synthesis mocapnav::retarget mocapnav::body mocapnav::render mocapnav::report
         nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt TBB::tbb)
target_link_libraries(mocapnav_scenario PRIVATE mocapnav_ompl)
target_compile_definitions(mocapnav_scenario PRIVATE MOCAPNAV_OMPL_VERSION="${OMPL_VERSION}")

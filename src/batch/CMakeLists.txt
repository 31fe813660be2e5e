mocapnav_module(batch
    SOURCES data_source.cpp character.cpp pipeline.cpp plan_outputs.cpp scenario.cpp render_scenario.cpp batch_file.cpp progress.cpp
            scenario_metrics.cpp batch_runner.cpp db_figures.cpp ompl_log.cpp
    DEPS mocapnav::core mocapnav::mocap mocapnav::motiondb mocapnav::scene mocapnav::planner
         mocapnav::segment mocapnav::synthesis mocapnav::render mocapnav::report
         nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt TBB::tbb)
target_link_libraries(mocapnav_batch PRIVATE mocapnav_ompl)
target_compile_definitions(mocapnav_batch PRIVATE MOCAPNAV_OMPL_VERSION="${OMPL_VERSION}")

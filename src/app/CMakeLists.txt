add_executable(mocapnav main.cpp data_options.cpp pipeline.cpp character.cpp clip_commands.cpp db_commands.cpp
    db_figures.cpp plan_command.cpp plan_outputs.cpp scenario.cpp run_command.cpp)
target_link_libraries(mocapnav PRIVATE mocapnav::core mocapnav::mocap mocapnav::motiondb mocapnav::scene mocapnav::planner mocapnav::segment mocapnav::synthesis mocapnav::report
                      CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt mocapnav_options)

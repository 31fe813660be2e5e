add_executable(mocapnav main.cpp data_options.cpp clip_commands.cpp clip_info_command.cpp db_commands.cpp
    plan_command.cpp run_command.cpp render_options.cpp render_command.cpp
    batch_commands.cpp compare_command.cpp retarget_command.cpp scenes_command.cpp
    bench_command.cpp)
target_link_libraries(mocapnav PRIVATE mocapnav::core mocapnav::mocap mocapnav::motiondb
                      mocapnav::scene mocapnav::planner mocapnav::segment mocapnav::synthesis mocapnav::retarget
                      mocapnav::render mocapnav::report mocapnav::compare mocapnav::scenario mocapnav::batch mocapnav::scenegen mocapnav::planbench
                      CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt mocapnav_options)

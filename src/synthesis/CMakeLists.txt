mocapnav_module(synthesis
    SOURCES pose.cpp rig.cpp gait_cycles.cpp path_frame.cpp locomotion_controller.cpp jump_controller.cpp
            bend_controller.cpp crawl_controller.cpp crawl_bridge.cpp crawl_cycles.cpp crawl_length.cpp transitions.cpp pelvis_smoothing.cpp foot_ik.cpp support_targets.cpp support_planting.cpp arm_planting.cpp obstacle_distance.cpp arm_clearance.cpp foot_clearance.cpp quality_metrics.cpp motion_synthesizer.cpp
    DEPS mocapnav::segment mocapnav::motiondb mocapnav::mocap mocapnav::scene mocapnav::planner
         nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt ${VTK_LIBRARIES})

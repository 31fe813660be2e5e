mocapnav_module(planner
    SOURCES box_model.cpp chainmail.cpp collision_world.cpp box_model_checker.cpp bezier.cpp curve_checker.cpp
            box_model_state_space.cpp chainmail_sampler.cpp bezier_motion_validator.cpp planning_context.cpp
            roadmap.cpp roadmap_query.cpp path_postprocess.cpp planner.cpp ompl_planners.cpp path_clearance.cpp
    DEPS mocapnav::scene mocapnav::core Eigen3::Eigen mocapnav_ompl
    PRIVATE_DEPS fmt::fmt)

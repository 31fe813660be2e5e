mocapnav_module(mocap
    SOURCES bvh_parser.cpp bvh_writer.cpp skeleton.cpp clip.cpp forward_kinematics.cpp
            body_parts.cpp joint_names.cpp structural_mapping.cpp manifest.cpp clip_library.cpp
            clip_stats.cpp
    DEPS mocapnav::core Eigen3::Eigen
    PRIVATE_DEPS TBB::tbb yaml-cpp fmt::fmt)
target_include_directories(mocapnav_mocap SYSTEM PRIVATE ${FAST_FLOAT_INCLUDE_DIR})

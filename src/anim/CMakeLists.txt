# Animation basics below synthesis/ and retarget/: poses and their forward kinematics, the
# character rig and clips on it, rotation vectors, sequence smoothing, two-bone IK, body capsules.
mocapnav_module(anim
    SOURCES pose.cpp rig.cpp two_bone_ik.cpp body_capsules.cpp
    DEPS mocapnav::mocap mocapnav::core Eigen3::Eigen)

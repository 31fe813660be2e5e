# Motion onto another humanoid skeleton (`--skeleton FILE.bvh`): joints matched through the
# body parts and the arm and spine chains, rotations carried with the rest-pose differences,
# root motion scaled by the leg lengths, feet kept by the synthesis' leg IK.
mocapnav_module(retarget
    SOURCES body_chains.cpp humanoid_skeleton.cpp retargeter.cpp retarget_check.cpp
    DEPS mocapnav::mocap mocapnav::anim nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt mocapnav::core)

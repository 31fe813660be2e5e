mocapnav_test(anim pose_test.cpp two_bone_ik_test.cpp)

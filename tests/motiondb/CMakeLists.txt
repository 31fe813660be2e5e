mocapnav_test(motiondb height_vector_test.cpp)

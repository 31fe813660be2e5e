mocapnav_test(motiondb height_vector_test.cpp kernel_pca_test.cpp behaviour_classifier_test.cpp
              motion_database_test.cpp)

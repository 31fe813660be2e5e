mocapnav_test(compare frame_metrics_test.cpp tolerance_test.cpp noise_test_test.cpp flip_test.cpp)

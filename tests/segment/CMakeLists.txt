mocapnav_test(segment path_segmenter_test.cpp)
target_link_libraries(segment_tests PRIVATE mocapnav::scene)

mocapnav_test(crowd space_time_test.cpp body_separation_test.cpp crowd_planner_test.cpp)
target_link_libraries(crowd_tests PRIVATE mocapnav::scenegen)

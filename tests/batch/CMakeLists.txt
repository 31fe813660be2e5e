mocapnav_test(batch batch_file_test.cpp ompl_log_test.cpp)
target_link_libraries(batch_tests PRIVATE mocapnav_ompl)

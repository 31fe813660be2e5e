mocapnav_test(scenario ompl_log_test.cpp data_source_test.cpp crawl_scenes_test.cpp
              behaviours_match_test.cpp crowd_scenario_test.cpp)
target_link_libraries(scenario_tests PRIVATE mocapnav_ompl mocapnav::scenegen)

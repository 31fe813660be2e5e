# The crowd end to end (16 characters synthesized twice, then rendered) is a full-size test:
# under ASan it takes minutes; the crowd planner's own tests run there.
mocapnav_test(scenario ompl_log_test.cpp data_source_test.cpp crawl_scenes_test.cpp
              behaviours_match_test.cpp crowd_scenario_test.cpp
              FULL_SIZE "CrowdScenario.*")
target_link_libraries(scenario_tests PRIVATE mocapnav_ompl mocapnav::scenegen)

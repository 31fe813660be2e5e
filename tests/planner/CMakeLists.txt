mocapnav_test(planner chainmail_test.cpp planner_scenes_test.cpp)

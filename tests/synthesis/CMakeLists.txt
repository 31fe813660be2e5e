# One test binary for the synthesis rooms; the files mirror src/synthesis/<room>/<file>.cpp.
mocapnav_test(synthesis locomotion/gait_cycles_test.cpp locomotion/locomotion_controller_test.cpp
              passes/obstacle_distance_test.cpp passes/transitions_test.cpp
              passes/pelvis_smoothing_test.cpp crawl/crawl_support_planting_test.cpp
              motion_synthesizer_test.cpp)
target_link_libraries(synthesis_tests PRIVATE mocapnav::retarget)

mocapnav_test(scenegen scene_families_test.cpp steerbench_import_test.cpp)
target_link_libraries(scenegen_tests PRIVATE mocapnav::scene)

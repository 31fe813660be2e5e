mocapnav_test(mocap bvh_parser_test.cpp forward_kinematics_test.cpp shared_clips_test.cpp
              structural_mapping_test.cpp humanoid_fixtures.cpp humanoid_mapping_test.cpp)
target_include_directories(mocap_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(mocap_tests PRIVATE fmt::fmt)

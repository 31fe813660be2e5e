mocapnav_test(retarget retarget_test.cpp ${CMAKE_SOURCE_DIR}/tests/mocap/humanoid_fixtures.cpp)
target_link_libraries(retarget_tests PRIVATE fmt::fmt)
target_include_directories(retarget_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)

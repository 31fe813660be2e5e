# Every input a fuzzer ever crashed on (tests/fuzz/regressions/<harness>/), and the seed
# inputs (fuzz/seeds/<harness>/), replayed through the same harnesses in the normal suite.
add_executable(fuzz_regression_tests regression_test.cpp ${CMAKE_SOURCE_DIR}/fuzz/harnesses.cpp)
target_include_directories(fuzz_regression_tests PRIVATE ${CMAKE_SOURCE_DIR}/fuzz)
target_link_libraries(fuzz_regression_tests PRIVATE mocapnav::batch mocapnav::planner
                      mocapnav::motiondb mocapnav::mocap mocapnav::scene mocapnav::compare
                      mocapnav_test_support
                      mocapnav_test_main mocapnav_options)
gtest_discover_tests(fuzz_regression_tests DISCOVERY_MODE PRE_TEST
                     PROPERTIES ENVIRONMENT "MOCAPNAV_TEST_TMP=${CMAKE_BINARY_DIR}/test_tmp")

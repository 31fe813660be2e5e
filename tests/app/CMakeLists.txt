# End-to-end tests of the mocapnav binary.
add_executable(app_tests cli_runner.cpp clip_cli_test.cpp db_cli_test.cpp plan_cli_test.cpp run_cli_test.cpp
    render_cli_test.cpp batch_cli_test.cpp batch_worker_test.cpp compare_cli_test.cpp
    compare_noise_cli_test.cpp clip_info_cli_test.cpp blender_import_test.cpp retarget_cli_test.cpp ${CMAKE_SOURCE_DIR}/tests/mocap/humanoid_fixtures.cpp)
target_include_directories(app_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(app_tests PRIVATE MOCAPNAV_CLI="$<TARGET_FILE:mocapnav>")
target_link_libraries(app_tests PRIVATE mocapnav_test_support mocapnav::core mocapnav::mocap mocapnav::render mocapnav::report mocapnav_test_main
                      nlohmann_json::nlohmann_json fmt::fmt mocapnav_options)
add_dependencies(app_tests mocapnav)
gtest_discover_tests(app_tests DISCOVERY_MODE PRE_TEST
                     PROPERTIES ENVIRONMENT "MOCAPNAV_TEST_TMP=${CMAKE_BINARY_DIR}/test_tmp")

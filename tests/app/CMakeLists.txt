# End-to-end tests of the mocapnav binary.
add_executable(app_tests cli_runner.cpp clip_cli_test.cpp db_cli_test.cpp plan_cli_test.cpp budget_signal_cli_test.cpp run_cli_test.cpp
    render_cli_test.cpp batch_cli_test.cpp batch_worker_test.cpp compare_cli_test.cpp
    compare_noise_cli_test.cpp clip_info_cli_test.cpp blender_import_test.cpp retarget_cli_test.cpp ${CMAKE_SOURCE_DIR}/tests/mocap/humanoid_fixtures.cpp)
target_include_directories(app_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(app_tests PRIVATE MOCAPNAV_CLI="$<TARGET_FILE:mocapnav>")
target_link_libraries(app_tests PRIVATE mocapnav_test_support mocapnav::core mocapnav::mocap mocapnav::render mocapnav::report mocapnav_test_main
                      nlohmann_json::nlohmann_json fmt::fmt mocapnav_options)
add_dependencies(app_tests mocapnav)
# Each file is an end-to-end suite with helpers of its own (MakeBatch, Scene, ...) that differ
# in what they make: compiled one by one, not in a unity batch.
set_target_properties(app_tests PROPERTIES UNITY_BUILD OFF)
# The end-to-end tests that render scenes at full size, compare renders, open Chromium or
# Blender, or run batches of several processes (see mocapnav_full_size_tests).
mocapnav_full_size_tests(app_tests
    "RunCli.Sigint*:CompareCli.*:CompareNoiseCli.*:RenderCli.*:BlenderImport.*:BatchWorkers.*:BatchCli.ARerun*:BatchCli.Shards*:BatchCli.CtrlC*:BatchCli.ReportOpens*" MODULE app)

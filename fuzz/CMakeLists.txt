# libFuzzer harnesses for every reader of outside input (the 'fuzz' preset: clang with
# -fsanitize=fuzzer-no-link,address,undefined on all of mocapnav's code). ci/fuzz builds the
# target 'fuzzers' and runs them.
add_library(mocapnav_fuzz_harnesses STATIC harnesses.cpp ${CMAKE_SOURCE_DIR}/src/batch/batch_file.cpp)
target_include_directories(mocapnav_fuzz_harnesses PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# batch_file.cpp alone, not the batch library (which would pull in every stage).
target_link_libraries(mocapnav_fuzz_harnesses PUBLIC mocapnav::core mocapnav::mocap
                      mocapnav::motiondb mocapnav::scene mocapnav::planner mocapnav::compare
                      mocapnav_options)

add_custom_target(fuzzers)
foreach(harness bvh manifest scene batch db_config motion_db roadmap tolerance)
    add_executable(fuzz_${harness} fuzz_main.cpp)
    target_compile_definitions(fuzz_${harness} PRIVATE MOCAPNAV_HARNESS="${harness}")
    target_link_libraries(fuzz_${harness} PRIVATE mocapnav_fuzz_harnesses mocapnav_options)
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers fuzz_${harness})
endforeach()

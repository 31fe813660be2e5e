include(GoogleTest)
# mocapnav_full_size_tests(TARGET FILTER [MODULE M]): registers TARGET's tests, those matching the gtest
# filter FILTER labelled full_size. Such tests prove pixels, files and clients at full size in
# the release build; under ASan they would take minutes re-running uninstrumented libraries
# (ci/test runs the asan build with -LE full_size). One pattern list, taken and left out:
# every test is registered exactly once.
function(mocapnav_full_size_tests target filter)
    cmake_parse_arguments(ARG "" "MODULE" "" ${ARGN})
    gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                         TEST_FILTER "-${filter}"
                         PROPERTIES ENVIRONMENT "MOCAPNAV_TEST_TMP=${CMAKE_BINARY_DIR}/test_tmp"
                                    LABELS "${ARG_MODULE}")
    gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                         TEST_FILTER "${filter}"
                         PROPERTIES ENVIRONMENT "MOCAPNAV_TEST_TMP=${CMAKE_BINARY_DIR}/test_tmp"
                                    LABELS "full_size;${ARG_MODULE}")
endfunction()

# mocapnav_test(MODULE SOURCES... [FULL_SIZE FILTER]): one test executable per module, its
# tests labelled MODULE (`ctest --preset release -L '^MODULE$'` runs them).
function(mocapnav_test module)
    cmake_parse_arguments(ARG "" "FULL_SIZE" "" ${ARGN})
    add_executable(${module}_tests ${ARG_UNPARSED_ARGUMENTS})
    target_link_libraries(${module}_tests PRIVATE mocapnav::${module} mocapnav_test_support mocapnav_test_main mocapnav_options)
    if(ARG_FULL_SIZE)
        mocapnav_full_size_tests(${module}_tests "${ARG_FULL_SIZE}" MODULE ${module})
    else()
        gtest_discover_tests(${module}_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                             PROPERTIES ENVIRONMENT "MOCAPNAV_TEST_TMP=${CMAKE_BINARY_DIR}/test_tmp"
                                        LABELS ${module})
    endif()
endfunction()

add_library(mocapnav_test_support STATIC support/test_data.cpp support/bvh_fixtures.cpp)
# main() for every test binary: gtest_main, but a failed SetUpTestSuite fails the run
# instead of showing its tests as skipped.
add_library(mocapnav_test_main STATIC support/test_main.cpp)
target_link_libraries(mocapnav_test_main PUBLIC GTest::gtest PRIVATE mocapnav_options)
target_include_directories(mocapnav_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mocapnav_test_support PUBLIC mocapnav::core GTest::gtest PRIVATE fmt::fmt mocapnav_options)

add_subdirectory(core)
add_subdirectory(mocap)
add_subdirectory(anim)
add_subdirectory(motiondb)
add_subdirectory(app)
add_subdirectory(scene)
add_subdirectory(planner)
add_subdirectory(scenegen)
add_subdirectory(crowd)
add_subdirectory(segment)
add_subdirectory(synthesis)
add_subdirectory(retarget)
add_subdirectory(body)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(scenario)
add_subdirectory(batch)
add_subdirectory(planbench)
add_subdirectory(compare)
add_subdirectory(fuzz)
add_subdirectory(ci)

# The committed image-regression baseline (tests/regression/), rendered and compared under
# every Embree ISA: what ci/test runs as a user's CI would. Without MOCAPNAV_PER_ISA_TESTS
# (the asan preset), once, under the ISA Embree picks.
if(MOCAPNAV_PER_ISA_TESTS)
    set(regression_isas sse4.2 avx avx2 avx512)
else()
    set(regression_isas auto)
endif()
foreach(isa ${regression_isas})
    add_test(NAME regression_baseline_${isa}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/run.sh ${isa} $<TARGET_FILE:mocapnav>
                     ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/regression/${isa})
    set_tests_properties(regression_baseline_${isa} PROPERTIES SKIP_RETURN_CODE 77
                         LABELS "regression;full_size" TIMEOUT 1200)
endforeach()

mocapnav_test(render renderer_test.cpp image_video_test.cpp mannequin_test.cpp golden_test.cpp
              render_test_scenes.cpp)
target_link_libraries(render_tests PRIVATE mocapnav::report TBB::tbb)
target_compile_definitions(render_tests PRIVATE
    MOCAPNAV_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/golden")

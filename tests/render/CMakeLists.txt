mocapnav_test(render renderer_test.cpp image_video_test.cpp mannequin_test.cpp golden_test.cpp
              render_test_scenes.cpp embree_isa_test.cpp camera_test.cpp
              frame_annotations_test.cpp cached_render_test.cpp denoiser_test.cpp
              material_test.cpp cutaway_test.cpp
              # Left to the release build: five of the six cameras of the cached-render
              # comparison (the cached renderer's code is the same for every camera, and the
              # comparison is among the slowest tests under ASan), and the checks that compare pixel values across Embree
              # ISAs and thread counts, which ASan, blind to uninstrumented Embree and to
              # races, cannot see more of.
              FULL_SIZE "Cameras/CachedRender.*/t*:Cameras/CachedRender.*/c*:Cameras/CachedRender.*/e*:Cameras/CachedRender.*/g*:EmbreeIsa.EveryIsaRenders*:CachedRenderCheck.SamePixelsWhateverTheThreadCount")
target_link_libraries(render_tests PRIVATE mocapnav::report TBB::tbb)

# The renderer and golden tests once more under every Embree ISA (MOCAPNAV_EMBREE_ISA), so a
# developer's AVX-512 machine cannot hide an AVX2-only bug, nor the reverse. On a CPU that
# lacks an ISA its tests are skipped, and say so.
if(MOCAPNAV_PER_ISA_TESTS)
    foreach(isa sse4.2 avx avx2 avx512)
        gtest_discover_tests(render_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                             TEST_PREFIX "isa_${isa}." TEST_FILTER "Renderer*:Golden*:EmbreeIsa*:Cameras/CachedRender*:CachedRenderCheck*:DenoisedRender*"
                             PROPERTIES LABELS "render_isa" SKIP_RETURN_CODE 77
                             ENVIRONMENT "MOCAPNAV_TEST_TMP=${CMAKE_BINARY_DIR}/test_tmp/${isa}"
                             ENVIRONMENT_MODIFICATION "MOCAPNAV_EMBREE_ISA=set:${isa}")
    endforeach()
endif()

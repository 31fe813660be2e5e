# Benchmarks (Google Benchmark): speed is measured here, never in unit tests.
function(mocapnav_bench name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE benchmark::benchmark mocapnav_options)
endfunction()

mocapnav_bench(bvh_parse_bench bvh_parse_bench.cpp)
target_link_libraries(bvh_parse_bench PRIVATE mocapnav::mocap)

mocapnav_bench(motiondb_bench motiondb_bench.cpp one_core_main.cpp)
target_link_libraries(motiondb_bench PRIVATE mocapnav::motiondb TBB::tbb)

mocapnav_bench(planner_bench planner_bench.cpp one_core_main.cpp)
target_link_libraries(planner_bench PRIVATE mocapnav::planner mocapnav::scene TBB::tbb)

mocapnav_bench(segment_bench segment_bench.cpp)
target_link_libraries(segment_bench PRIVATE mocapnav::segment mocapnav::scene TBB::tbb fmt::fmt)

mocapnav_bench(synthesis_bench synthesis_bench.cpp one_core_main.cpp)
target_link_libraries(synthesis_bench PRIVATE mocapnav::synthesis mocapnav::retarget TBB::tbb fmt::fmt)

mocapnav_bench(render_bench render_bench.cpp render_side_by_side.cpp body_bench.cpp)
target_link_libraries(render_bench PRIVATE mocapnav::render mocapnav::scene mocapnav::scenario
                      mocapnav::compare TBB::tbb fmt::fmt nlohmann_json::nlohmann_json)

mocapnav_bench(compare_bench compare_bench.cpp one_core_main.cpp)
target_link_libraries(compare_bench PRIVATE mocapnav::compare)

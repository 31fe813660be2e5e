# Whole-body synthesis (paper Sec. 6), in rooms that depend one way:
#   frames -> locomotion -> events -> crawl -> passes -> synthesis (the synthesizer and its audit).
add_subdirectory(frames)
add_subdirectory(locomotion)
add_subdirectory(events)
add_subdirectory(crawl)
add_subdirectory(passes)

mocapnav_module(synthesis
    SOURCES quality_metrics.cpp motion_synthesizer.cpp
    DEPS mocapnav::synthesis_passes mocapnav::synthesis_crawl mocapnav::synthesis_events
         mocapnav::segment mocapnav::motiondb mocapnav::mocap mocapnav::scene mocapnav::planner
         nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt)

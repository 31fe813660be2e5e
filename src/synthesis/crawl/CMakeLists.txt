# The crawl: its controller and cycles, the bridge into and out of it, its length, and the
# planting of its knees, hands and elbows on the floor.
mocapnav_module(synthesis_crawl
    SOURCES crawl_controller.cpp crawl_cycles.cpp crawl_bridge.cpp crawl_length.cpp
            crawl_support_targets.cpp crawl_support_planting.cpp crawl_arm_planting.cpp
    DEPS mocapnav::synthesis_events)

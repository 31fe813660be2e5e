# One library per pipeline stage; dependencies point down the pipeline, and only app/ knows them all.
add_subdirectory(core)
add_subdirectory(mocap)
add_subdirectory(motiondb)
add_subdirectory(scene)
add_subdirectory(planner)
add_subdirectory(segment)
add_subdirectory(report)
add_subdirectory(app)

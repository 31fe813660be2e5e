# One library per pipeline stage; dependencies point down the pipeline. scenario/ composes the
# stages into one scenario, batch/ runs many; only app/ (the CLI) knows them all.
add_subdirectory(core)
add_subdirectory(mocap)
add_subdirectory(motiondb)
add_subdirectory(scene)
add_subdirectory(planner)
add_subdirectory(segment)
add_subdirectory(synthesis)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(scenario)
add_subdirectory(batch)
add_subdirectory(app)

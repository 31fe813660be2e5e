mocapnav_module(core
    SOURCES error.cpp rng.cpp stage.cpp atomic_file.cpp mapped_file.cpp log.cpp strict_yaml.cpp palette.cpp build_info.cpp
            ${CMAKE_BINARY_DIR}/generated/git_revision.cpp
    DEPS Eigen3::Eigen fmt::fmt spdlog::spdlog yaml-cpp)

# The git revision, refreshed at every build (the file changes only with the revision).
add_custom_target(mocapnav_git_revision
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
            -DOUT=${CMAKE_BINARY_DIR}/generated/git_revision.cpp -P ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake
    BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_revision.cpp
    COMMENT "git revision")
add_dependencies(mocapnav_core mocapnav_git_revision)
set(build_type "${CMAKE_BUILD_TYPE}")
if(MOCAPNAV_SANITIZE)
    string(APPEND build_type "+asan+ubsan")
endif()
target_compile_definitions(mocapnav_core PRIVATE MOCAPNAV_BUILD_TYPE="${build_type}")

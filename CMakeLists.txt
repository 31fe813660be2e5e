cmake_minimum_required(VERSION 3.22)
project(mocapnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOCAPNAV_WERROR "Treat compiler warnings as errors" OFF)
option(MOCAPNAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOCAPNAV_BUILD_BENCH "Build the benchmarks in bench/" ON)
# The render, golden and regression tests once more under every Embree ISA. The asan preset
# turns it off: Embree's kernels are not instrumented, so only the release build can tell
# the ISAs apart, and under ASan the repeats cost about half the stage.
option(MOCAPNAV_PER_ISA_TESTS "Register the render and regression tests once per Embree ISA" ON)
# The libFuzzer harnesses need clang. The asan preset builds them beside the tests, from the
# same sanitized objects: one build serves the ASan tests and the fuzzing.
option(MOCAPNAV_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; the 'asan' preset)" OFF)

# Where the shared data is looked for when neither --mocap nor MOCAPNAV_MOCAP says.
set(MOCAPNAV_DEFAULT_DATA_DIR "${CMAKE_SOURCE_DIR}/data" CACHE PATH "Default mocap data folder")

# ccache keeps rebuilds of unchanged files cheap across fresh clones (CI builds one each run).
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)


enable_testing()
add_subdirectory(src)
add_subdirectory(tests)
if(MOCAPNAV_FUZZ)
    add_subdirectory(fuzz)
endif()
if(MOCAPNAV_BUILD_BENCH)
    add_subdirectory(bench)
endif()

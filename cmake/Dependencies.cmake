# Third-party libraries, all from Debian 12 packages (ci/install-deps installs them).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
if(MOCAPNAV_BUILD_BENCH)
    find_package(benchmark REQUIRED)
endif()
find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h REQUIRED)
find_package(Boost 1.74 REQUIRED)     # compare/: Boost.Math's Student t quantile (header-only)
find_package(tinyxml2 REQUIRED)       # scenegen/: SteerBench test cases (XML, with line numbers)

# Heavy libraries: each is linked only by the module that needs it.
find_package(ompl REQUIRED)           # planner/: OMPL_INCLUDE_DIRS, OMPL_LIBRARIES (no target)
find_package(embree 3.13 REQUIRED)    # render/
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOGeometry IOPLY IOXML
             FiltersCore)             # scene/ (mesh files), report/ (.vtp exports)
# OpenImageIO's CMake config wants /usr/include/opencv4; pkg-config does not.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)

add_library(mocapnav_ompl INTERFACE)
target_include_directories(mocapnav_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(mocapnav_ompl INTERFACE ${OMPL_LIBRARIES})

find_program(GNUPLOT_EXECUTABLE gnuplot)

mocapnav_module(core
    SOURCES error.cpp rng.cpp stage.cpp atomic_file.cpp mapped_file.cpp log.cpp strict_yaml.cpp palette.cpp
    DEPS Eigen3::Eigen fmt::fmt spdlog::spdlog yaml-cpp)

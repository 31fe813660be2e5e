mocapnav_module(report
    SOURCES process.cpp figure.cpp
    DEPS mocapnav::core
    PRIVATE_DEPS fmt::fmt)

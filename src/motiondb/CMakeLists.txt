mocapnav_module(motiondb
    SOURCES height_vector.cpp clip_analysis.cpp
    DEPS mocapnav::mocap Eigen3::Eigen
    PRIVATE_DEPS yaml-cpp fmt::fmt TBB::tbb)

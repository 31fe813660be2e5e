mocapnav_module(motiondb
    SOURCES height_vector.cpp clip_analysis.cpp motion_example.cpp kernel_pca.cpp database_config.cpp
            motion_database.cpp database_io.cpp behaviour_classifier.cpp evaluation.cpp
    DEPS mocapnav::mocap Eigen3::Eigen nlohmann_json::nlohmann_json
    PRIVATE_DEPS yaml-cpp fmt::fmt TBB::tbb)

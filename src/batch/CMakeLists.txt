# Running many scenarios: batch files, shards, worker processes, progress, up-to-date skipping.
mocapnav_module(batch
    SOURCES batch_file.cpp output_lock.cpp progress.cpp worker_pool.cpp scenario_job.cpp fingerprint.cpp
            scenario_worker.cpp batch_runner.cpp
    DEPS mocapnav::core mocapnav::scenario nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt TBB::tbb)

mocapnav_test(batch batch_file_test.cpp worker_pool_test.cpp progress_test.cpp
    scenario_job_test.cpp)

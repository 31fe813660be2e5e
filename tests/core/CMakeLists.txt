mocapnav_test(core rng_test.cpp atomic_file_test.cpp error_test.cpp budget_test.cpp checked_number_test.cpp)

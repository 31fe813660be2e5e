mocapnav_test(batch batch_file_test.cpp)

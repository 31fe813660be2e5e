mocapnav_test(scene scene_file_test.cpp)

mocapnav_test(report report_test.cpp)

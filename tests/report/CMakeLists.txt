mocapnav_test(report report_test.cpp scenario_section_test.cpp)

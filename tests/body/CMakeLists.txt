mocapnav_test(body skinned_body_test.cpp body_checks_test.cpp)
target_link_libraries(body_tests PRIVATE fmt::fmt)

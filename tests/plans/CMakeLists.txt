add_executable(plans_tests units_test.cpp)
target_link_libraries(plans_tests PRIVATE prehend::plans GTest::gtest_main)
gtest_discover_tests(plans_tests DISCOVERY_TIMEOUT 30)

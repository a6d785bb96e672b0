add_executable(behaviors_tests outcome_test.cpp)
target_link_libraries(behaviors_tests PRIVATE prehend::behaviors GTest::gtest_main)
gtest_discover_tests(behaviors_tests DISCOVERY_TIMEOUT 30)

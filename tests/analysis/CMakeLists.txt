add_executable(analysis_tests glove_test.cpp classification_test.cpp)
target_link_libraries(analysis_tests PRIVATE prehend::analysis GTest::gtest_main)
target_compile_definitions(analysis_tests PRIVATE PREHEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(analysis_tests DISCOVERY_TIMEOUT 30)

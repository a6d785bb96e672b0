add_executable(behaviors_tests outcome_test.cpp box_faces_test.cpp grasp_taxonomy_test.cpp dichotomy_test.cpp
               motion_planner_test.cpp)
target_link_libraries(behaviors_tests PRIVATE prehend::behaviors GTest::gtest_main)
target_compile_definitions(behaviors_tests PRIVATE PREHEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(behaviors_tests DISCOVERY_TIMEOUT 30)

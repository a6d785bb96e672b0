add_executable(motor_tests dof_merge_test.cpp move_joints_test.cpp joint_path_test.cpp finger_closing_test.cpp step_program_test.cpp)
target_link_libraries(motor_tests PRIVATE prehend::motor GTest::gtest_main)
gtest_discover_tests(motor_tests DISCOVERY_TIMEOUT 30)

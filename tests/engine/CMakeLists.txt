add_executable(engine_tests
  body_test.cpp
  anthropometry_test.cpp
  body_parameters_test.cpp
  kinematics_test.cpp
  motion_metrics_test.cpp
  body_mesh_test.cpp
  arm_ik_test.cpp
  finger_ik_test.cpp
  leg_ik_test.cpp
  collision_world_test.cpp
  recording_test.cpp
  render_test.cpp
  grasp_quality_test.cpp
  grasp_holding_test.cpp
  rig_import_test.cpp
  animation_export_test.cpp
  shape_test.cpp
)
find_package(assimp REQUIRED)
target_link_libraries(engine_tests PRIVATE prehend::engine assimp::assimp GTest::gtest_main)
target_include_directories(engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(engine_tests PRIVATE PREHEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 30)

add_executable(engine_allocation_tests allocation_test.cpp)
target_link_libraries(engine_allocation_tests PRIVATE prehend::engine GTest::gtest_main)
target_compile_definitions(engine_allocation_tests PRIVATE PREHEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(engine_allocation_tests DISCOVERY_TIMEOUT 30)

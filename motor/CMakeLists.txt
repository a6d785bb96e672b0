add_library(prehend_motor
  src/dof_merge.cpp
  src/motor_program.cpp
  src/motor_control.cpp
  src/programs.cpp
  src/step_program.cpp
  src/joint_path.cpp
  src/finger_closing.cpp
)
add_library(prehend::motor ALIAS prehend_motor)
target_include_directories(prehend_motor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(prehend_motor PUBLIC prehend::engine)

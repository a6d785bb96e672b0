add_library(prehend_engine
  src/error.cpp
  src/body.cpp
  src/body_parameters.cpp
  src/anthropometry.cpp
  src/kinematics.cpp
  src/ik_result.cpp
  src/arm_ik.cpp
  src/finger_ik.cpp
)
add_library(prehend::engine ALIAS prehend_engine)
target_include_directories(prehend_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(prehend_engine PUBLIC Eigen3::Eigen)
target_compile_definitions(prehend_engine PRIVATE PREHEND_DEFAULT_ASSET_DIR="${PREHEND_ASSET_DIR}")

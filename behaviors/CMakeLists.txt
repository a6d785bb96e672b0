add_library(prehend_behaviors
  src/outcome.cpp
  src/behavior.cpp
  src/grasp_types.cpp
  src/grasp_frames.cpp
  src/reach.cpp
  src/reach_planner.cpp
  src/grasp.cpp
  src/carry.cpp
)
add_library(prehend::behaviors ALIAS prehend_behaviors)
target_include_directories(prehend_behaviors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(prehend_behaviors PUBLIC prehend::motor)

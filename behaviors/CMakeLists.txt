find_package(tinyxml2 REQUIRED)
# OMPL (Debian libompl-dev 1.5). Its CMake config also lists Boost's .so
# links, which Debian's package does not pull in; libompl.so carries them.
find_path(PREHEND_OMPL_INCLUDE_DIR ompl/geometric/planners/rrt/RRTConnect.h PATH_SUFFIXES ompl-1.5 REQUIRED)
find_library(PREHEND_OMPL_LIBRARY NAMES ompl REQUIRED)

# The grasp taxonomy is data (assets/grasps/taxonomy.xml), compiled in so the
# program needs no installed files; editing it re-runs CMake.
set(PREHEND_TAXONOMY_FILE ${PROJECT_SOURCE_DIR}/assets/grasps/taxonomy.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PREHEND_TAXONOMY_FILE})
file(READ ${PREHEND_TAXONOMY_FILE} PREHEND_TAXONOMY_XML)
configure_file(src/taxonomy_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/taxonomy_data.cpp @ONLY)

add_library(prehend_behaviors
  ${CMAKE_CURRENT_BINARY_DIR}/taxonomy_data.cpp
  src/grasp_taxonomy.cpp
  src/outcome.cpp
  src/behavior.cpp
  src/grasp_types.cpp
  src/grasp_choice.cpp
  src/posture_generation.cpp
  src/grasp_frames.cpp
  src/box_faces.cpp
  src/reach.cpp
  src/reach_planner.cpp
  src/step_planner.cpp
  src/motion_planner.cpp
  src/grasp.cpp
  src/posture.cpp
  src/carry.cpp
)
add_library(prehend::behaviors ALIAS prehend_behaviors)
target_include_directories(prehend_behaviors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(prehend_behaviors PUBLIC prehend::motor PRIVATE tinyxml2::tinyxml2 ${PREHEND_OMPL_LIBRARY})
# OMPL's headers (and Boost's) are not ours: no warnings from them.
target_include_directories(prehend_behaviors SYSTEM PRIVATE ${PREHEND_OMPL_INCLUDE_DIR})

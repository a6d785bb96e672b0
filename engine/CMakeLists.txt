find_package(PkgConfig REQUIRED)
find_package(assimp REQUIRED)
# Bullet has no imported CMake target; pkg-config's is the clean route. The
# prefix must not be BULLET (it collides with CMake's FindBullet variables).
# Double precision: float GJK misplaces a sphere against a cylinder by up to
# 9 mm (measured), far beyond the 2 mm contact tolerance.
pkg_check_modules(BULLETCOLL REQUIRED IMPORTED_TARGET bullet-float64)
# OSMesa alone, not libGL (see renderer.cpp).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Qhull REQUIRED)
# GLPK (Debian libglpk-dev) ships neither a CMake config nor a .pc file.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)

add_library(prehend_engine
  src/error.cpp
  src/body.cpp
  src/body_parameters.cpp
  src/anthropometry.cpp
  src/kinematics.cpp
  src/body_mesh.cpp
  src/ik_result.cpp
  src/arm_ik.cpp
  src/finger_ik.cpp
  src/leg_ik.cpp
  src/primitive.cpp
  src/mesh_import.cpp
  src/primitive_fit.cpp
  src/scene.cpp
  src/hand_sensors.cpp
  src/collision_world.cpp
  src/sphere_mesh_contact.cpp
  src/text_format.cpp
  src/recording.cpp
  src/motion_metrics.cpp
  src/draw_list.cpp
  src/renderer.cpp
  src/video.cpp
  src/joint_naming.cpp
  src/rig_import.cpp
  src/animation_export.cpp
  src/grasp_quality.cpp
  src/grasp_wrench_space.cpp
  src/grasp_holding.cpp
)
add_library(prehend::engine ALIAS prehend_engine)
target_include_directories(prehend_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(prehend_engine PUBLIC Eigen3::Eigen PRIVATE assimp::assimp PkgConfig::BULLETCOLL PkgConfig::OSMESA PNG::PNG Qhull::qhullcpp Qhull::qhull_r ${GLPK_LIBRARY})
target_include_directories(prehend_engine PRIVATE ${GLPK_INCLUDE_DIR})
target_compile_definitions(prehend_engine PRIVATE PREHEND_DEFAULT_ASSET_DIR="${PREHEND_ASSET_DIR}")
# qhull's C++ headers (2020.2) name constructors with template-ids, which
# C++20 rejects: this one file is compiled as C++17.
set_source_files_properties(src/grasp_quality.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")

find_package(nlohmann_json 3 REQUIRED)

# Grasp analysis (paper 000 §4): data-glove recordings, their mapping to the
# hand's DOFs, replay in the scene, features at three levels, classification
# in the taxonomy; and synthesis of test recordings from the engine's grasps.
add_library(prehend_analysis
  src/glove.cpp
  src/glove_mapping.cpp
  src/synthesis.cpp
  src/grasp_analysis.cpp
)
add_library(prehend::analysis ALIAS prehend_analysis)
target_include_directories(prehend_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(prehend_analysis PUBLIC prehend::plans PRIVATE nlohmann_json::nlohmann_json)

find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(prehend_plans
  src/units.cpp
  src/xml_reader.cpp
  src/scene_file.cpp
  src/plan_file.cpp
  src/run.cpp
  src/report.cpp
  src/saved_run.cpp
  src/sweep.cpp
)
add_library(prehend::plans ALIAS prehend_plans)
target_include_directories(prehend_plans PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(prehend_plans PUBLIC prehend::behaviors nlohmann_json::nlohmann_json PRIVATE tinyxml2::tinyxml2)

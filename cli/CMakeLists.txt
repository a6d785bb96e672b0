find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_executable(prehend
  main.cpp
  body_command.cpp
  ik_command.cpp
  scene_command.cpp
  export_command.cpp
  sweep_command.cpp
  taxonomy_command.cpp
  analyze_command.cpp
  posture_command.cpp
  outputs.cpp
  plan_command.cpp
  evaluate_command.cpp
  cli_support.cpp
)
target_link_libraries(prehend PRIVATE prehend::plans prehend::analysis nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(prehend PRIVATE PREHEND_VERSION="${PROJECT_VERSION}"
                                           PREHEND_SOURCE_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/plans/schema")

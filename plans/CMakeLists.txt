add_library(prehend_plans
  src/units.cpp
)
add_library(prehend::plans ALIAS prehend_plans)
target_include_directories(prehend_plans PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(prehend_plans PUBLIC prehend::behaviors)

# The scenario suite ("take anything a person can take from a table"): one
# ctest test per row of scenarios.csv, named scenario.<plan basename>, run
# by run_scenario.sh (a feasible plan must succeed within the contact
# tolerance; an infeasible one must fail with a reason matching the row's
# regular expression). Labels: "scenario" and the row's category, so
# `ctest -L scenario` or `ctest -L clutter` selects them. Every run is one
# prehend process; the tests ask for one processor each.
#
# scenarios.csv: plan,category,feasible,expect,known. The plan path is
# relative to this folder; expect (a POSIX extended regular expression, no commas) is
# empty for feasible rows; known is "gap" for a scenario Prehend does not do
# yet (docs/scenarios.md says why): its test is expected to fail (WILL_FAIL),
# so that the day it passes, the test fails until the row is updated.
find_package(nlohmann_json 3 REQUIRED)
add_executable(scenario_check scenario_check.cpp)
target_link_libraries(scenario_check PRIVATE nlohmann_json::nlohmann_json)

set(PREHEND_SCENARIO_CSV ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.csv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PREHEND_SCENARIO_CSV})
file(STRINGS ${PREHEND_SCENARIO_CSV} prehend_scenario_rows)
set(prehend_scenario_count 0)
foreach(row IN LISTS prehend_scenario_rows)
  if(row MATCHES "^plan,category,feasible,expect,known" OR row MATCHES "^[ \t]*(#|$)")
    continue()
  endif()
  if(NOT row MATCHES "^([^,]+),([^,]+),(yes|no),([^,]*),(gap|)$")
    message(FATAL_ERROR "${PREHEND_SCENARIO_CSV}: bad row '${row}' (want plan,category,yes|no,expect,gap|)")
  endif()
  set(plan ${CMAKE_MATCH_1})
  set(category ${CMAKE_MATCH_2})
  set(feasible ${CMAKE_MATCH_3})
  set(expect "${CMAKE_MATCH_4}")
  set(known "${CMAKE_MATCH_5}")
  get_filename_component(base ${plan} NAME_WE)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${plan})
    message(FATAL_ERROR "${PREHEND_SCENARIO_CSV}: no plan file ${plan}")
  endif()
  if(feasible STREQUAL "no" AND expect STREQUAL "")
    message(FATAL_ERROR "${PREHEND_SCENARIO_CSV}: ${plan} must fail but has no expected reason")
  endif()
  if(feasible STREQUAL "yes")
    set(expect_args "")
  else()
    set(expect_args "${expect}")
  endif()
  add_test(NAME scenario.${base}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario.sh $<TARGET_FILE:prehend>
                   ${CMAKE_CURRENT_SOURCE_DIR}/${plan} ${CMAKE_CURRENT_BINARY_DIR}/out/${base} ${feasible} ${expect_args})
  set_tests_properties(scenario.${base} PROPERTIES LABELS "scenario;${category}" TIMEOUT 300 PROCESSORS 1
                       ENVIRONMENT SCENARIO_CHECK=$<TARGET_FILE:scenario_check>)
  if(known STREQUAL "gap")
    set_tests_properties(scenario.${base} PROPERTIES WILL_FAIL TRUE LABELS "scenario;${category};known-gap")
  endif()
  math(EXPR prehend_scenario_count "${prehend_scenario_count} + 1")
endforeach()
message(STATUS "Scenario suite: ${prehend_scenario_count} scenarios from scenarios.csv")

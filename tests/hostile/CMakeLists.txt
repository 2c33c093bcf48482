# Hostile submissions: every variants/<name>.cpp replaces one student file (its `// replaces:`
# line names the unit) and does one hostile thing. Each becomes a runner,
# grade-runner-hostile-<name> = runner + tasks + the variant + the reference for every other
# unit, which test_hostile grades with `grade --runner` and compares with the untouched stubs;
# it also grades the variants as a batch of submission folders (`grade --batch`).
if(NOT DEC_HAVE_SOLUTIONS)
  return()
endif()

set(DEC_HOSTILE_RESULTS_DIR ${CMAKE_CURRENT_BINARY_DIR}/results)
file(GLOB _variants CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/variants/*.cpp)
set(_runners "")
foreach(_file ${_variants})
  get_filename_component(_name ${_file} NAME_WE)
  file(STRINGS ${_file} _replaces REGEX "^// replaces: ")
  string(REGEX REPLACE "^// replaces: *" "" _unit "${_replaces}")
  string(MAKE_C_IDENTIFIER "${_unit}" _replaced)
  if(NOT _replaced IN_LIST DEC_UNITS)
    message(FATAL_ERROR "tests/hostile/variants/${_name}.cpp: '// replaces: ${_unit}' names no exercise unit")
  endif()
  set(_runner grade-runner-hostile-${_name})
  add_executable(${_runner} $<TARGET_OBJECTS:dec_grader_tasks> ${_file})
  foreach(_id ${DEC_UNITS})
    if(NOT _id STREQUAL _replaced)
      target_sources(${_runner} PRIVATE $<TARGET_OBJECTS:reference_${_id}>)
    endif()
  endforeach()
  target_include_directories(${_runner} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${_runner} PRIVATE DEC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DEC_BINARY_DIR="${CMAKE_BINARY_DIR}"
                             DEC_HOSTILE_RESULTS_DIR="${DEC_HOSTILE_RESULTS_DIR}" DEC_HOSTILE_RESULTS_SUFFIX=".results.json")
  target_compile_options(${_runner} PRIVATE -Wno-unused-parameter -Wno-return-type -Wno-infinite-recursion)
  target_link_libraries(${_runner} PRIVATE dec_grader_data dec_framework)
  list(APPEND _runners ${_runner})
endforeach()

add_executable(test_hostile test_hostile.cpp $<TARGET_OBJECTS:dec_test_main>)
target_include_directories(test_hostile PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(test_hostile PRIVATE DEC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DEC_BINARY_DIR="${CMAKE_BINARY_DIR}"
                           DEC_HOSTILE_RESULTS_DIR="${DEC_HOSTILE_RESULTS_DIR}")
target_link_libraries(test_hostile PRIVATE Catch2::Catch2 nlohmann_json::nlohmann_json)
# `grading` builds the judge, every runner and every unit's stub and reference objects, which the
# batch case's grader kit names.
add_dependencies(test_hostile grading ${_runners})
dec_check_test_names(${CMAKE_CURRENT_SOURCE_DIR}/test_hostile.cpp)
catch_discover_tests(test_hostile EXTRA_ARGS --warn NoTests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} PROPERTIES TIMEOUT 900)

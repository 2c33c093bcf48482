# The grader: `grade` (the judge: framework + engine + checks, never exercise code) and the
# runners (framework + tasks + exercise units), one per way of choosing the units:
#   grade-runner-student           every unit from assignments/
#   grade-runner-reference         every unit from solutions/
#   grade-runner-isolated-<unit>   <unit> from assignments/, the rest from solutions/

add_library(dec_grader_data STATIC engine/RunnerData.cpp)
target_include_directories(dec_grader_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dec_grader_data PUBLIC dec_framework nlohmann_json::nlohmann_json)

# Runner side.
file(GLOB DEC_GRADER_TASK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tasks/*.cpp)
add_library(dec_grader_tasks OBJECT engine/TaskRegistry.cpp runner/main.cpp ${DEC_GRADER_TASK_SOURCES})
target_link_libraries(dec_grader_tasks PRIVATE dec_grader_data)

function(dec_add_runner name flavor)
  add_executable(${name} $<TARGET_OBJECTS:dec_grader_tasks>)
  dec_link_exercises(${name} ${flavor} ${ARGN})
  target_link_libraries(${name} PRIVATE dec_grader_data)
endfunction()

dec_add_runner(grade-runner-student student)
set(_unit_table "[")
set(_separator "")
foreach(_id ${DEC_UNITS})
  # The exercise labels of a unit are the TODO(...) markers in its stub file.
  file(READ ${DEC_ASSIGNMENTS_DIR}/${DEC_UNIT_NAME_${_id}}.cpp _text)
  string(REGEX MATCHALL "TODO\\(([^)]+)\\)" _markers "${_text}")
  set(_labels "")
  set(_label_separator "")
  foreach(_marker ${_markers})
    string(REGEX REPLACE "TODO\\(([^)]+)\\)" "\\1" _label "${_marker}")
    if(NOT _labels MATCHES "\"${_label}\"")
      string(APPEND _labels "${_label_separator}\"${_label}\"")
      set(_label_separator ", ")
    endif()
  endforeach()
  string(APPEND _unit_table "${_separator}\n  {\"id\": \"${_id}\", \"unit\": \"${DEC_UNIT_NAME_${_id}}\", \"labels\": [${_labels}]}")
  set(_separator ",")
  if(DEC_HAVE_SOLUTIONS)
    dec_add_runner(grade-runner-isolated-${_id} isolated ${_id})
  endif()
endforeach()
string(APPEND _unit_table "\n]\n")
file(GENERATE OUTPUT ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/grader-units.json CONTENT "${_unit_table}")
if(DEC_HAVE_SOLUTIONS)
  dec_add_runner(grade-runner-reference reference)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/GraderKit.cmake)
dec_write_grader_kit(${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/grader-kit.json ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})

# Judge side.
file(GLOB DEC_GRADER_CHECK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/checks/*.cpp)
add_library(dec_grader_engine STATIC engine/CheckRegistry.cpp engine/Spec.cpp engine/Sandbox.cpp engine/Judge.cpp engine/Report.cpp
            engine/GraderKit.cpp engine/SubmissionBuild.cpp engine/Batch.cpp engine/StudentSpec.cpp engine/Plot.cpp)
target_link_libraries(dec_grader_engine PUBLIC dec_grader_data)
add_library(dec_grader_checks OBJECT ${DEC_GRADER_CHECK_SOURCES})
target_link_libraries(dec_grader_checks PRIVATE dec_grader_engine)
add_executable(grade grade/main.cpp $<TARGET_OBJECTS:dec_grader_checks>)
target_link_libraries(grade PRIVATE dec_grader_engine dec_app_common)
target_compile_definitions(grade PRIVATE DEC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DEC_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# Everything `grade` needs (the judge, every runner and so every unit's objects), for builds that
# only grade: `cmake --build build --target grading`.
add_custom_target(grading)
add_dependencies(grading grade grade-runner-student)
if(DEC_HAVE_SOLUTIONS)
  add_dependencies(grading grade-runner-reference)
  foreach(_id ${DEC_UNITS})
    add_dependencies(grading grade-runner-isolated-${_id})
  endforeach()
endif()

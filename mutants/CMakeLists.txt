# Mutation testing (scripts/mutation-test). For every exercise unit, a runner
# grade-runner-mutant-<unit id> built like grade-runner-reference except that the unit's source
# is <build>/mutants/src/<chapter>/<file>.cpp, which the script overwrites with one patched
# solution at a time. Only that file is recompiled; everything else is the main build's objects.
# Excluded from `all`: the default build never sees a mutant.
if(NOT DEC_HAVE_SOLUTIONS)
  return()
endif()
foreach(_unit ${DEC_UNITS})
  set(_source ${CMAKE_CURRENT_BINARY_DIR}/src/${DEC_UNIT_NAME_${_unit}}.cpp)
  if(NOT EXISTS ${_source})
    file(READ ${DEC_SOLUTIONS_DIR}/${DEC_UNIT_NAME_${_unit}}.cpp _text)
    file(WRITE ${_source} "${_text}")
  endif()
  set(_runner grade-runner-mutant-${_unit})
  add_executable(${_runner} EXCLUDE_FROM_ALL $<TARGET_OBJECTS:dec_grader_tasks> ${_source})
  foreach(_id ${DEC_UNITS})
    if(NOT _id STREQUAL _unit)
      target_sources(${_runner} PRIVATE $<TARGET_OBJECTS:reference_${_id}>)
    endif()
  endforeach()
  target_link_libraries(${_runner} PRIVATE dec_grader_data dec_framework)
endforeach()

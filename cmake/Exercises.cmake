# Exercise units. Every .cpp directly inside assignments/<chapter>/ is one unit: it defines some
# of the exercises the framework declares. solutions/<chapter>/ holds a file of the same name
# defining the same symbols. A program picks, per unit, the student or the reference object:
#   student     every unit from assignments/
#   reference   every unit from solutions/
#   isolated    one unit from assignments/, all the others from solutions/
# Unit ids are "<chapter>/<file stem>", e.g. "ch06-laplacian/coding04_buildLaplacian".

set(DEC_ASSIGNMENTS_DIR ${CMAKE_SOURCE_DIR}/assignments)
set(DEC_SOLUTIONS_DIR ${CMAKE_SOURCE_DIR}/solutions)
set(DEC_UNITS "")
set(DEC_HAVE_SOLUTIONS OFF)
if(EXISTS ${DEC_SOLUTIONS_DIR})
  set(DEC_HAVE_SOLUTIONS ON)
endif()

file(GLOB _chapters RELATIVE ${DEC_ASSIGNMENTS_DIR} ${DEC_ASSIGNMENTS_DIR}/ch*)
list(SORT _chapters)
foreach(_chapter ${_chapters})
  if(NOT IS_DIRECTORY ${DEC_ASSIGNMENTS_DIR}/${_chapter})
    continue()
  endif()
  file(GLOB _sources RELATIVE ${DEC_ASSIGNMENTS_DIR}/${_chapter} CONFIGURE_DEPENDS
       ${DEC_ASSIGNMENTS_DIR}/${_chapter}/*.cpp)
  list(SORT _sources)
  foreach(_source ${_sources})
    get_filename_component(_stem ${_source} NAME_WE)
    string(MAKE_C_IDENTIFIER "${_chapter}_${_stem}" _id)
    list(APPEND DEC_UNITS ${_id})
    set(DEC_UNIT_NAME_${_id} "${_chapter}/${_stem}")
    add_library(student_${_id} OBJECT ${DEC_ASSIGNMENTS_DIR}/${_chapter}/${_source})
    target_link_libraries(student_${_id} PRIVATE dec_framework)
    # Stubs name parameters they do not use yet.
    target_compile_options(student_${_id} PRIVATE -Wno-unused-parameter)
    if(DEC_HAVE_SOLUTIONS)
      if(NOT EXISTS ${DEC_SOLUTIONS_DIR}/${_chapter}/${_source})
        message(FATAL_ERROR "solutions/${_chapter}/${_source} is missing: solutions/ must mirror assignments/")
      endif()
      add_library(reference_${_id} OBJECT ${DEC_SOLUTIONS_DIR}/${_chapter}/${_source})
      target_link_libraries(reference_${_id} PRIVATE dec_framework)
    endif()
  endforeach()
endforeach()
list(LENGTH DEC_UNITS _count)
message(STATUS "Exercise units: ${_count}; reference solutions: ${DEC_HAVE_SOLUTIONS}")

# dec_link_exercises(<target> student|reference|isolated [<unit id>])
function(dec_link_exercises target flavor)
  set(_objects "")
  foreach(_id ${DEC_UNITS})
    if(flavor STREQUAL "student" OR (flavor STREQUAL "isolated" AND _id STREQUAL "${ARGV2}"))
      list(APPEND _objects $<TARGET_OBJECTS:student_${_id}>)
    else()
      list(APPEND _objects $<TARGET_OBJECTS:reference_${_id}>)
    endif()
  endforeach()
  target_sources(${target} PRIVATE ${_objects})
  target_link_libraries(${target} PRIVATE dec_framework)
endfunction()

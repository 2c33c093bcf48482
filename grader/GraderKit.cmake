# The grader kit: a JSON file telling `grade --batch` how to build one submission's runners
# without CMake — the compiler and the exact flags of the exercise units, every unit's stub and
# reference object files, the runner's own objects and the libraries a runner links.
#
#   dec_write_grader_kit(<output file> <folder of prebuilt runners, or "">
#                        [<object library with extra runner tasks> ...])
#
# Prebuilt runners are the main build's grade-runner-isolated-<unit>: batch grading uses them
# for the units a submission does not hold. A kit with extra tasks (the grader's tests) has none.

# Appends to <out> the files a program linking <target> must name, dependencies after their users.
function(_dec_kit_libraries target out)
  set(_files ${${out}})
  if(target MATCHES "^\\$<LINK_ONLY:(.*)>$")
    set(target ${CMAKE_MATCH_1})
  endif()
  if(TARGET ${target})
    get_target_property(_type ${target} TYPE)
    get_target_property(_imported ${target} IMPORTED)
    if(NOT _type STREQUAL "INTERFACE_LIBRARY")
      list(APPEND _files "$<TARGET_LINKER_FILE:${target}>")
    endif()
    if(_imported OR _type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(_deps ${target} INTERFACE_LINK_LIBRARIES)
    else()
      get_target_property(_deps ${target} LINK_LIBRARIES)
    endif()
    if(_deps)
      foreach(_dep ${_deps})
        _dec_kit_libraries(${_dep} _files)
      endforeach()
    endif()
  elseif(IS_ABSOLUTE "${target}" OR target MATCHES "^-")
    list(APPEND _files "${target}")
  elseif(target)
    list(APPEND _files "-l${target}")
  endif()
  set(${out} ${_files} PARENT_SCOPE)
endfunction()

function(_dec_kit_json_list out)
  set(_text "")
  set(_separator "")
  foreach(_item ${ARGN})
    string(APPEND _text "${_separator}\"${_item}\"")
    set(_separator ", ")
  endforeach()
  set(${out} "[${_text}]" PARENT_SCOPE)
endfunction()

function(dec_write_grader_kit output prebuilt)
  list(GET DEC_UNITS 0 _first)
  set(_unit student_${_first})
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _config)
  separate_arguments(_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_config}}")
  if(CMAKE_CXX_EXTENSIONS)
    list(APPEND _flags ${CMAKE_CXX${CMAKE_CXX_STANDARD}_EXTENSION_COMPILE_OPTION})
  else()
    list(APPEND _flags ${CMAKE_CXX${CMAKE_CXX_STANDARD}_STANDARD_COMPILE_OPTION})
  endif()
  if(CMAKE_POSITION_INDEPENDENT_CODE)
    list(APPEND _flags ${CMAKE_CXX_COMPILE_OPTIONS_PIC})
  endif()
  _dec_kit_json_list(_flags_json ${_flags})
  separate_arguments(_link_flags UNIX_COMMAND
                     "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_config}} ${CMAKE_EXE_LINKER_FLAGS} ${CMAKE_EXE_LINKER_FLAGS_${_config}}")
  _dec_kit_json_list(_link_flags_json ${_link_flags})

  set(_libraries "")
  _dec_kit_libraries(dec_grader_data _libraries)
  _dec_kit_libraries(dec_framework _libraries)
  list(REVERSE _libraries)
  list(REMOVE_DUPLICATES _libraries)  # keeps the last occurrence of each: users before dependencies
  list(REVERSE _libraries)
  _dec_kit_json_list(_libraries_json ${_libraries})

  set(_tasks "$<TARGET_OBJECTS:dec_grader_tasks>")
  foreach(_extra ${ARGN})
    list(APPEND _tasks "$<TARGET_OBJECTS:${_extra}>")
  endforeach()

  set(_units "")
  set(_separator "")
  foreach(_id ${DEC_UNITS})
    set(_reference "")
    if(DEC_HAVE_SOLUTIONS)
      set(_reference "$<TARGET_OBJECTS:reference_${_id}>")
    endif()
    string(APPEND _units "${_separator}\n    {\"id\": \"${_id}\", \"unit\": \"${DEC_UNIT_NAME_${_id}}\", "
                         "\"stub_object\": \"$<TARGET_OBJECTS:student_${_id}>\", \"reference_object\": \"${_reference}\"}")
    set(_separator ",")
  endforeach()

  set(_q "\", \"")
  file(GENERATE OUTPUT ${output} CONTENT "{
  \"compiler\": \"${CMAKE_CXX_COMPILER}\",
  \"compile_flags\": ${_flags_json},
  \"compile_options\": [\"$<JOIN:$<TARGET_PROPERTY:${_unit},COMPILE_OPTIONS>,${_q}>\"],
  \"definitions\": [\"$<JOIN:$<TARGET_PROPERTY:${_unit},COMPILE_DEFINITIONS>,${_q}>\"],
  \"include_dirs\": [\"$<JOIN:$<TARGET_PROPERTY:${_unit},INCLUDE_DIRECTORIES>,${_q}>\"],
  \"source_dir\": \"${CMAKE_SOURCE_DIR}\",
  \"link_flags\": ${_link_flags_json},
  \"task_objects\": [\"$<JOIN:${_tasks},${_q}>\"],
  \"libraries\": ${_libraries_json},
  \"prebuilt_runners\": \"${prebuilt}\",
  \"have_solutions\": $<IF:$<BOOL:${DEC_HAVE_SOLUTIONS}>,true,false>,
  \"units\": [${_units}
  ]
}
")
endfunction()

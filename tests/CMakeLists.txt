# Catch2 suites, one executable per folder, each Catch2 test case a ctest entry:
#   tests/framework  the framework alone (mesh, I/O, linear algebra, generators)
#   tests/reference  the reference solutions (needs solutions/)
#   tests/grader     the grader engine and sandbox
#   tests/viewer     the viewer core (when the viewer is built)
include(Catch)
add_library(dec_test_main OBJECT main.cpp)
target_link_libraries(dec_test_main PUBLIC Catch2::Catch2)

# ctest runs each Catch2 test case by its name: a name with ';' is split by CMake, and one
# starting with '-' is read by Catch2 as an option. Refuse both at configure time.
function(dec_check_test_names)
  foreach(_file ${ARGN})
    file(STRINGS ${_file} _bad REGEX "TEST_CAS[E]\\(\"(-|[^\"]*;)")
    if(_bad)
      message(FATAL_ERROR "${_file}: a Catch2 test name may not start with '-' or contain ';': ${_bad}")
    endif()
  endforeach()
endfunction()

function(dec_add_test_suite name folder)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT _sources)
    return()
  endif()
  dec_check_test_names(${_sources})
  add_executable(${name} ${_sources} $<TARGET_OBJECTS:dec_test_main>)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE DEC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DEC_BINARY_DIR="${CMAKE_BINARY_DIR}")
  target_link_libraries(${name} PRIVATE Catch2::Catch2 dec_framework nlohmann_json::nlohmann_json ${ARGN})
  catch_discover_tests(${name} EXTRA_ARGS --warn NoTests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} PROPERTIES TIMEOUT 600)
endfunction()

dec_add_test_suite(test_framework framework)
if(TARGET test_framework AND TARGET dec)
  add_dependencies(test_framework dec)  # test_cli_info runs bin/dec
endif()
if(DEC_HAVE_SOLUTIONS)
  dec_add_test_suite(test_reference reference)
  if(TARGET test_reference)
    dec_link_exercises(test_reference reference)
    target_include_directories(test_reference PRIVATE ${CMAKE_SOURCE_DIR}/grader)  # checks/IndependentHomology.h
  endif()
endif()
# tests/viewer: the viewer core without a GL context; viewer/screenshots: rendered frames (Xvfb).
if(TARGET dec_viewer)
  dec_add_test_suite(test_viewer viewer dec_viewer)
  # The chapter 8 singularity bookkeeping of apps/viewer needs no GL context: tested with the core.
  target_sources(test_viewer PRIVATE ${CMAKE_SOURCE_DIR}/apps/viewer/SingularityLayout.cpp)
  target_include_directories(test_viewer PRIVATE ${CMAKE_SOURCE_DIR}/apps/viewer)
  add_subdirectory(viewer/screenshots)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/grader/CMakeLists.txt)
  add_subdirectory(grader)
endif()
# tests/fuzz: the loader fuzz target's replay over its regressions and seeds; tests/hostile:
# hostile submissions graded through the sandbox; mutants/: the runners of scripts/mutation-test.
foreach(_folder fuzz hostile)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_folder}/CMakeLists.txt)
    add_subdirectory(${_folder})
  endif()
endforeach()
if(EXISTS ${CMAKE_SOURCE_DIR}/mutants/CMakeLists.txt)
  add_subdirectory(${CMAKE_SOURCE_DIR}/mutants ${CMAKE_BINARY_DIR}/mutants)
endif()

# README.md: every command of its code blocks is run here or names the test that runs it. (Not in
# a student release, which has neither the reference build nor the instructors' tests.)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/readme/check-readme-commands)
  add_test(NAME readme_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme/check-readme-commands ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(readme_commands PROPERTIES TIMEOUT 300)
endif()
# handouts/: the committed figures match scripts/make-figures, which still renders (Xvfb).
if(TARGET viewer-reference AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/handouts/check-figures)
  add_test(NAME handout_figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/handouts/check-figures ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(handout_figures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

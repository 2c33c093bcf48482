# The grader's own tests: a judge and a runner with extra, deliberately misbehaving tasks
# (selftest_*.cpp), driven by specs/selftest.json, plus unit tests of the engine.
add_executable(grade-selftest ${CMAKE_SOURCE_DIR}/grader/grade/main.cpp $<TARGET_OBJECTS:dec_grader_checks> selftest_checks.cpp)
target_link_libraries(grade-selftest PRIVATE dec_grader_engine dec_app_common)
target_compile_definitions(grade-selftest PRIVATE DEC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DEC_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

add_executable(grade-runner-selftest $<TARGET_OBJECTS:dec_grader_tasks> selftest_tasks.cpp)
if(DEC_HAVE_SOLUTIONS)
  dec_link_exercises(grade-runner-selftest reference)
else()
  dec_link_exercises(grade-runner-selftest student)
endif()
target_link_libraries(grade-runner-selftest PRIVATE dec_grader_data)

file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_grader ${_sources} $<TARGET_OBJECTS:dec_test_main>)
target_include_directories(test_grader PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/grader)
target_compile_definitions(test_grader PRIVATE DEC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DEC_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(test_grader PRIVATE Catch2::Catch2 dec_grader_engine $<TARGET_OBJECTS:dec_grader_checks>)
add_dependencies(test_grader grade grade-selftest grade-runner-selftest grade-runner-student)
# The [slow] tests each build a second tree: a high COST makes ctest start them first, so the
# quick tests fill the other core instead of the slow ones running alone at the end.
dec_check_test_names(${_sources})
catch_discover_tests(test_grader TEST_SPEC "~[slow]" EXTRA_ARGS --warn NoTests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                     PROPERTIES TIMEOUT 600)
catch_discover_tests(test_grader TEST_SPEC "[slow]" EXTRA_ARGS --warn NoTests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                     PROPERTIES TIMEOUT 900 COST 1000)

# Batch grading is tested with its own grader kit: the runner's tasks plus batch_tasks.cpp, and
# no prebuilt runners (every runner a test needs is linked from the kit).
add_library(dec_grader_batch_test_tasks OBJECT batch_tasks.cpp)
target_link_libraries(dec_grader_batch_test_tasks PRIVATE dec_grader_data)
dec_write_grader_kit(${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/grader-kit-batchtest.json "" dec_grader_batch_test_tasks)
add_dependencies(test_grader dec_grader_batch_test_tasks grading)

# Benchmarks of the reference solutions (bench/README.md; run them with scripts/bench). They
# link solutions/, so a student release, which has none, does not build them.
if(NOT DEC_HAVE_SOLUTIONS)
  message(STATUS "Benchmarks: off (no solutions/ in this tree)")
  return()
endif()

add_library(dec_bench_support STATIC BenchSupport.cpp)
target_link_libraries(dec_bench_support PUBLIC dec_framework nlohmann_json::nlohmann_json)

# One program per chapter or component, each linked with the reference solutions.
set(DEC_BENCH_PROGRAMS bench_laplacian bench_halfedge bench_cholesky bench_parameterization
                       bench_vectorfields)
foreach(_name ${DEC_BENCH_PROGRAMS})
  add_executable(${_name} ${_name}.cpp)
  dec_link_exercises(${_name} reference)
  target_link_libraries(${_name} PRIVATE dec_bench_support)
endforeach()
target_link_libraries(bench_halfedge PRIVATE tinyobjloader::tinyobjloader_double)

# The grader's timings drive the real programs; the report collects everything.
add_executable(bench_grader bench_grader.cpp)
target_link_libraries(bench_grader PRIVATE dec_bench_support)
add_executable(bench_report bench_report.cpp)
target_link_libraries(bench_report PRIVATE nlohmann_json::nlohmann_json)

# Sparse LU backends on the Hodge 2-form system (not part of scripts/bench; it placed the LU threshold).
add_executable(bench_lu bench_lu.cpp)
dec_link_exercises(bench_lu reference)
target_link_libraries(bench_lu PRIVATE dec_bench_support)
if(DEC_HAVE_UMFPACK)
  target_compile_definitions(bench_lu PRIVATE DEC_HAVE_UMFPACK)
  target_include_directories(bench_lu PRIVATE ${UMFPACK_INCLUDE_DIR})
  target_link_libraries(bench_lu PRIVATE ${UMFPACK_LIBRARY})
endif()

add_custom_target(benchmarks DEPENDS ${DEC_BENCH_PROGRAMS} bench_lu bench_grader bench_report)

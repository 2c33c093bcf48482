# The loader fuzz target (LoaderHarness.cpp), used two ways:
#  - inside the main build (tests/CMakeLists.txt adds this folder): `replay-loader`, the same
#    checks without libFuzzer, run by ctest over the regression inputs and the seed corpus;
#  - as its own project with clang (scripts/fuzz-loader configures it: cmake -S tests/fuzz):
#    `fuzz-loader`, libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer over the
#    loader (MeshIO, MeshBuilder, Mesh) and tinyobjloader, all compiled with instrumentation.

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(dec_fuzz LANGUAGES CXX)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "the fuzz build needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Catch2 2 REQUIRED)  # MeshInvariants.h includes Catch2's header (no Catch2 code runs)

  get_filename_component(DEC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  set(DEC_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(-O1 -g ${DEC_SANITIZE} -fsanitize=fuzzer-no-link)
  add_link_options(${DEC_SANITIZE})

  # Only what reading a file needs; tinyobjloader from its header, so it is instrumented too.
  add_library(dec_loader_instrumented STATIC
    ${DEC_ROOT}/framework/src/MeshIO.cpp ${DEC_ROOT}/framework/src/MeshBuilder.cpp ${DEC_ROOT}/framework/src/Mesh.cpp ${DEC_ROOT}/framework/src/LaplacianPattern.cpp
    TinyObjLoader.cpp)
  target_include_directories(dec_loader_instrumented PUBLIC ${DEC_ROOT}/framework/include)
  target_compile_definitions(dec_loader_instrumented PUBLIC TINYOBJLOADER_USE_DOUBLE)
  target_link_libraries(dec_loader_instrumented PUBLIC Eigen3::Eigen)

  add_executable(fuzz-loader FuzzLoader.cpp LoaderHarness.cpp)
  target_include_directories(fuzz-loader PRIVATE ${DEC_ROOT}/tests)
  target_link_libraries(fuzz-loader PRIVATE dec_loader_instrumented Catch2::Catch2)
  target_link_options(fuzz-loader PRIVATE -fsanitize=fuzzer)

  # The replay program, instrumented, for reproducing a finding without libFuzzer's driver.
  add_executable(replay-loader-instrumented ReplayLoader.cpp LoaderHarness.cpp)
  target_include_directories(replay-loader-instrumented PRIVATE ${DEC_ROOT}/tests)
  target_link_libraries(replay-loader-instrumented PRIVATE dec_loader_instrumented Catch2::Catch2)
  return()
endif()

add_executable(replay-loader ReplayLoader.cpp LoaderHarness.cpp)
target_include_directories(replay-loader PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(replay-loader PRIVATE dec_framework Catch2::Catch2)
add_test(NAME fuzz.loader.replay COMMAND replay-loader ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${CMAKE_CURRENT_SOURCE_DIR}/seeds
                                          ${CMAKE_SOURCE_DIR}/tests/data)

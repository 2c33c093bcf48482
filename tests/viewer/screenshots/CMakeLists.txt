# viewer_screenshots_*: run the viewer offscreen under Xvfb (Mesa's llvmpipe on machines without a
# GPU) for every chapter mode and check the pixels of the frames. The check skips (ctest status
# "Skipped") when xvfb-run is not installed.
add_executable(viewer_screenshot_check ScreenshotCheck.cpp)
target_link_libraries(viewer_screenshot_check PRIVATE dec_viewer dec_framework)

# The mesh: DEC_VIEWER_TEST_MESH, else a closed sphere from meshes/, else any mesh there, else one
# the check generates itself.
set(DEC_VIEWER_TEST_MESH "" CACHE FILEPATH "Mesh for the viewer screenshot test (empty: choose one from meshes/)")
set(_mesh "${DEC_VIEWER_TEST_MESH}")
if(NOT _mesh)
  file(GLOB _shipped ${CMAKE_SOURCE_DIR}/meshes/*.obj)
  list(SORT _shipped)
  foreach(_candidate ${_shipped})
    get_filename_component(_name ${_candidate} NAME_WE)
    if(_name MATCHES "sphere" AND NOT _name MATCHES "noisy|hemi")
      set(_mesh ${_candidate})
      break()
    endif()
  endforeach()
  if(NOT _mesh AND _shipped)
    list(GET _shipped 0 _mesh)
  endif()
endif()
set(_mesh_args --generate-mesh)
if(_mesh)
  set(_mesh_args --mesh ${_mesh})
endif()
# Chapter 7 flattens a disk; chapter 8 needs handles (not torus.obj: star1 vanishes on the diagonals
# of its planar trapezoids). When these are missing the check generates stand-ins.
if(EXISTS ${CMAKE_SOURCE_DIR}/meshes/hemisphere.obj)
  list(APPEND _mesh_args --chapter-mesh 7=${CMAKE_SOURCE_DIR}/meshes/hemisphere.obj)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/meshes/genus-2.obj)
  list(APPEND _mesh_args --chapter-mesh 8=${CMAKE_SOURCE_DIR}/meshes/genus-2.obj)
endif()

set(_out ${CMAKE_BINARY_DIR}/viewer-screenshots)
if(TARGET viewer-reference)
  add_test(NAME viewer_screenshots_reference
           COMMAND viewer_screenshot_check --viewer $<TARGET_FILE:viewer-reference> ${_mesh_args} --out ${_out}/reference)
  set_tests_properties(viewer_screenshots_reference PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 100)
endif()
add_test(NAME viewer_screenshots_student
         COMMAND viewer_screenshot_check --viewer $<TARGET_FILE:viewer> --student ${_mesh_args} --out ${_out}/student)
set_tests_properties(viewer_screenshots_student PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 100)

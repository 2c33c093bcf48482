# The shared framework: mesh, I/O, linear algebra and DEC helpers. It declares every exercise
# but defines none of them.
file(GLOB DEC_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dec_framework STATIC ${DEC_FRAMEWORK_SOURCES})
target_include_directories(dec_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dec_framework PUBLIC Eigen3::Eigen PRIVATE tinyobjloader::tinyobjloader_double)
if(DEC_HAVE_CHOLMOD)
  target_compile_definitions(dec_framework PRIVATE DEC_HAVE_CHOLMOD)
  target_include_directories(dec_framework PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(dec_framework PRIVATE ${CHOLMOD_LIBRARY})
endif()
if(DEC_HAVE_UMFPACK)
  target_compile_definitions(dec_framework PRIVATE DEC_HAVE_UMFPACK)
  target_include_directories(dec_framework PRIVATE ${UMFPACK_INCLUDE_DIR})
  target_link_libraries(dec_framework PRIVATE ${UMFPACK_LIBRARY})
endif()
if(DEC_HAVE_CHOLMOD OR DEC_HAVE_UMFPACK)
  target_link_libraries(dec_framework PRIVATE ${SUITESPARSECONFIG_LIBRARY})
endif()

# The OpenGL viewer core (GLFW + OpenGL 3.3 + GLM), when those are installed.
if(DEC_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()

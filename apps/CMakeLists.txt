# Programs. Each exists in a student build (linking assignments/) and, when solutions/ is in the
# tree, a reference build (linking solutions/).
add_library(dec_app_common STATIC common/CommandLine.cpp common/LoadMesh.cpp common/Reexec.cpp)
target_include_directories(dec_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(dec_app_common PUBLIC dec_framework)

# The dec subcommands, compiled once and linked into both builds (an object library, so that
# every command's self-registration is kept by the linker).
file(GLOB DEC_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dec/commands/*.cpp)
add_library(dec_commands OBJECT dec/main.cpp ${DEC_COMMAND_SOURCES})
target_link_libraries(dec_commands PRIVATE dec_app_common nlohmann_json::nlohmann_json)

# dec_add_flavored_program(<name> <object library>): <name> (student) and <name>-reference.
function(dec_add_flavored_program name objects)
  add_executable(${name} $<TARGET_OBJECTS:${objects}> common/BuildFlavorStudent.cpp)
  dec_link_exercises(${name} student)
  target_link_libraries(${name} PRIVATE dec_app_common ${ARGN})
  if(DEC_HAVE_SOLUTIONS)
    add_executable(${name}-reference $<TARGET_OBJECTS:${objects}> common/BuildFlavorReference.cpp)
    dec_link_exercises(${name}-reference reference)
    target_link_libraries(${name}-reference PRIVATE dec_app_common ${ARGN})
  endif()
endfunction()

dec_add_flavored_program(dec dec_commands nlohmann_json::nlohmann_json)

# The viewer: the core lives in framework/viewer (dec_viewer); main.cpp and one file per chapter
# here. Every chapter file registers itself (DEC_VIEWER_CHAPTER), so adding one needs no edit.
if(TARGET dec_viewer)
  file(GLOB DEC_VIEWER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
  add_library(viewer_objects OBJECT ${DEC_VIEWER_APP_SOURCES})
  target_link_libraries(viewer_objects PRIVATE dec_app_common dec_viewer)
  dec_add_flavored_program(viewer viewer_objects dec_viewer)
endif()

# libmygl: the GL 1.x library, GLU and the OSMesa context API in one library.
# Sources are grouped by pipeline stage: state -> vertex -> clip -> rasterize -> fragment -> framebuffer,
# plus context/ (the OSMesa API, current context, errors) and glu/.
file(GLOB_RECURSE MYGL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.c)
file(GLOB MYGL_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/GL/*.h)

# The API layer is generated from GL/gl.h (src/api/gen_api.py): the exported gl* wrappers (display-list
# recording, honest stubs for unimplemented entry points) and exec_names.h, which every implementation
# file includes first so that its glFoo definitions become hidden exec_glFoo functions.  GLU is compiled
# without it: GLU calls the public entry points, so its calls are recorded into display lists.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(MYGL_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated_src)
set(MYGL_GENERATED
  ${MYGL_GENERATED_DIR}/generated/exec_names.h
  ${MYGL_GENERATED_DIR}/generated/api_wrappers.c
  ${MYGL_GENERATED_DIR}/generated/dlist_opcodes.h
  ${MYGL_GENERATED_DIR}/generated/dlist_save_protos.h
  ${MYGL_GENERATED_DIR}/generated/exec_ctx.h)
add_custom_command(
  OUTPUT ${MYGL_GENERATED}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MYGL_GENERATED_DIR}/generated
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/src/api/gen_api.py
          ${CMAKE_CURRENT_SOURCE_DIR}/include/GL/gl.h ${MYGL_GENERATED_DIR}/generated
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/api/gen_api.py ${CMAKE_CURRENT_SOURCE_DIR}/include/GL/gl.h
  COMMENT "Generating the GL API layer from GL/gl.h")
add_custom_target(mygl_generated_api DEPENDS ${MYGL_GENERATED})

set(MYGL_IMPL_SOURCES ${MYGL_SOURCES})
list(FILTER MYGL_IMPL_SOURCES EXCLUDE REGEX "/src/glu/")
set_source_files_properties(${MYGL_IMPL_SOURCES} PROPERTIES
  COMPILE_OPTIONS "-include;${MYGL_GENERATED_DIR}/generated/exec_names.h"
  OBJECT_DEPENDS ${MYGL_GENERATED_DIR}/generated/exec_names.h)
list(APPEND MYGL_SOURCES ${MYGL_GENERATED_DIR}/generated/api_wrappers.c)

find_package(Threads REQUIRED)

# All sources compile once, into an object library shared by the shared and the static library.
add_library(mygl_objects OBJECT ${MYGL_SOURCES})
target_include_directories(mygl_objects
  PUBLIC  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${MYGL_GENERATED_DIR})
target_compile_definitions(mygl_objects PRIVATE MYGL_BUILDING_LIBRARY=1 _GNU_SOURCE)
target_compile_options(mygl_objects PRIVATE -Wshadow -Wmissing-prototypes -Wno-unused-parameter)
set_target_properties(mygl_objects PROPERTIES
  C_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  POSITION_INDEPENDENT_CODE ON)
add_dependencies(mygl_objects mygl_generated_api)

function(mygl_configure_library tgt)
  target_include_directories(${tgt} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${tgt} PROPERTIES OUTPUT_NAME mygl LINKER_LANGUAGE C)
endfunction()

add_library(mygl SHARED $<TARGET_OBJECTS:mygl_objects>)
mygl_configure_library(mygl)
target_link_libraries(mygl PRIVATE Threads::Threads m)
set_target_properties(mygl PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_options(mygl PRIVATE -Wl,--no-undefined)

# The static library holds ONE relocatable object made with `ld -r`: an archive only extracts members
# for undefined symbols, so the wrappers' weak references to the implementations would otherwise stay
# unresolved in a static link.
set(MYGL_COMBINED_OBJECT ${CMAKE_CURRENT_BINARY_DIR}/mygl_combined.o)
add_custom_command(
  OUTPUT ${MYGL_COMBINED_OBJECT}
  COMMAND ${CMAKE_LINKER} -r -o ${MYGL_COMBINED_OBJECT} $<TARGET_OBJECTS:mygl_objects>
  DEPENDS $<TARGET_OBJECTS:mygl_objects>
  COMMAND_EXPAND_LISTS
  COMMENT "Combining mygl's objects for the static library")
add_library(mygl_static STATIC ${MYGL_COMBINED_OBJECT})
mygl_configure_library(mygl_static)
# A static library's dependencies must travel with it.
target_link_libraries(mygl_static INTERFACE Threads::Threads m)

add_library(mygl::mygl ALIAS mygl)
add_library(mygl::mygl_static ALIAS mygl_static)

install(TARGETS mygl mygl_static EXPORT myglTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${MYGL_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/GL)

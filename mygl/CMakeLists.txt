# libmygl: the GL 1.x library, GLU and the OSMesa context API in one library.
# Sources are grouped by pipeline stage: state -> vertex -> clip -> rasterize -> fragment -> framebuffer,
# plus context/ (the OSMesa API, current context, errors) and glu/.
file(GLOB_RECURSE MYGL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.c)
file(GLOB MYGL_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/GL/*.h)

find_package(Threads REQUIRED)

function(mygl_configure_library tgt)
  target_include_directories(${tgt}
    PUBLIC  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(${tgt} PRIVATE MYGL_BUILDING_LIBRARY=1 _GNU_SOURCE)
  target_compile_options(${tgt} PRIVATE -Wshadow -Wmissing-prototypes -Wno-unused-parameter)
  set_target_properties(${tgt} PROPERTIES
    C_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    OUTPUT_NAME mygl
    POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${tgt} PRIVATE Threads::Threads m)
endfunction()

add_library(mygl SHARED ${MYGL_SOURCES})
mygl_configure_library(mygl)
set_target_properties(mygl PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_options(mygl PRIVATE -Wl,--no-undefined)

add_library(mygl_static STATIC ${MYGL_SOURCES})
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

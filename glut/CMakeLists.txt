# libmyglut: a headless GLUT-compatible layer over the OSMesa API (docs/glut.md).  The same sources build
# twice: myglut against mygl (mygl's headers, linked to mygl only) and myglut_osmesa against Mesa's OSMesa
# and GLU (the system headers), so one GLUT program can be built against either and the frames compared.
set(MYGLUT_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/glut_window.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/glut_png.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/glut_shapes.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/glut_teapot.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/glut_fonts.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/glut_font_data.c)

function(myglut_library tgt)
  add_library(${tgt} STATIC ${MYGLUT_SOURCES})
  target_include_directories(${tgt} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_definitions(${tgt} PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_libraries(${tgt} PUBLIC ${ARGN} m)
  set_target_properties(${tgt} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# The reference build: Mesa's OSMesa (llvmpipe) and GLU, the system's GL headers.
myglut_library(myglut_osmesa PkgConfig::OSMESA PkgConfig::MESA_GLU)

# The mygl build: mygl's own include directory (from the mygl target) comes before the system's.
if(TARGET mygl)
  myglut_library(myglut mygl)
endif()

# The GLUT header is installed beside mygl's (the library itself is exported as mygl::glut by
# cmake/packaging.cmake).
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/include/GL/glut.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/GL)

# corpus/: classic GL 1.x GLUT programs (docs/glut.md).  Every <name>.c is built twice from the same
# source: corpus_<name>_osmesa (libmyglut_osmesa + Mesa's OSMesa + GLU) and corpus_<name>_mygl (libmyglut
# + mygl).  tests/corpus runs both and compares every frame and the standard output.
file(GLOB MYGL_CORPUS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
set(MYGL_CORPUS_PROGRAMS "" CACHE INTERNAL "names of the corpus programs")
set(_names "")
foreach(_src ${MYGL_CORPUS_SOURCES})
  get_filename_component(_name ${_src} NAME_WE)
  list(APPEND _names ${_name})
  add_executable(corpus_${_name}_osmesa ${_src})
  target_link_libraries(corpus_${_name}_osmesa PRIVATE myglut_osmesa)
  if(TARGET myglut)
    add_executable(corpus_${_name}_mygl ${_src})
    # A GLU entry point mygl does not export yet (the quadrics, mipmaps) must not break the build: the
    # program links with the symbol unresolved and tests/corpus reports it as "waits for <symbol>".
    target_link_libraries(corpus_${_name}_mygl PRIVATE myglut -Wl,--warn-unresolved-symbols)
  endif()
endforeach()
set(MYGL_CORPUS_PROGRAMS "${_names}" CACHE INTERNAL "names of the corpus programs")

# tests/texture: texturing against live OSMesa.
#   texture_vs_osmesa        texture_dump.c built for mygl and for OSMesa, outputs compared line for line:
#                            sampling (filters, mipmaps, LOD controls, wraps, env modes, perspective),
#                            internal formats and client types (readback and sampling), texgen and the
#                            texture matrix through GL_FEEDBACK, GLU mipmaps, queries and GL errors
#   texture_dump_osmesa_runs the reference build runs, twice identically
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)

mygl_tests_reference_exe(texture_dump_osmesa texture_dump.c)
mygl_tests_add_determinism(texture_dump_osmesa_runs texture texture_dump_osmesa)
if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(texture_dump_mygl texture_dump.c)
  mygl_tests_add_comparison(texture_vs_osmesa texture texture_dump_osmesa texture_dump_mygl)
else()
  mygl_tests_placeholder(texture_vs_osmesa)
endif()

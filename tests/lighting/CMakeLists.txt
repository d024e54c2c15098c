# tests/lighting: lighting, materials, normals and fog against OSMesa.
#   lighting_vs_osmesa   lighting_dump.c built for mygl and for OSMesa: the lighting state read back
#                        (glGetLight/glGetMaterial/glGet, errors) and 8192 random lit pixels, one lighting
#                        case each, compared line for line
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)

mygl_tests_reference_exe(lighting_dump_osmesa lighting_dump.c)
if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(lighting_dump_mygl lighting_dump.c)
  mygl_tests_add_comparison(lighting_vs_osmesa lighting lighting_dump_osmesa lighting_dump_mygl)
else()
  mygl_tests_placeholder(lighting_vs_osmesa)
endif()

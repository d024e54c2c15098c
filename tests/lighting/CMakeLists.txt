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

# lighting_fast_paths: the common-case lighting (mygl/src/vertex/lighting_shade_fast.c) and the four-lane
# lp_pow (mygl/src/util/gallivm_math4.h) against the general lighting_shade_vertex and lp_pow, bit for
# bit, on random states and inputs; linked against the static library to reach the internal API.
# SSE2 code: x86 only.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  add_executable(lighting_fast_paths lighting_fast_paths.c)
  target_include_directories(lighting_fast_paths PRIVATE ${PROJECT_SOURCE_DIR}/mygl/src)
  target_link_libraries(lighting_fast_paths PRIVATE mygl_static)
  add_test(NAME lighting_fast_paths COMMAND lighting_fast_paths)
  set_tests_properties(lighting_fast_paths PROPERTIES LABELS "mygl" TIMEOUT 300)
endif()

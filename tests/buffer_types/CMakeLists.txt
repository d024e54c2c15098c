# buffer_types_vs_osmesa: every OSMesa colour-buffer format x type pair (acceptance, reported sizes and
# bits, rendered contents with blending, logic op, clears and readback), one source built for mygl and
# OSMesa; the outputs must be identical.
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)
mygl_tests_reference_exe(buffer_types_dump_osmesa buffer_types_dump.c)
mygl_tests_add_determinism(buffer_types_dump_osmesa_runs buffer_types_dump buffer_types_dump_osmesa)
if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(buffer_types_dump_mygl buffer_types_dump.c)
  mygl_tests_add_comparison(buffer_types_vs_osmesa buffer_types_dump buffer_types_dump_osmesa buffer_types_dump_mygl)
else()
  mygl_tests_placeholder(buffer_types_vs_osmesa)
endif()

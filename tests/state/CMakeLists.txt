# state_vs_osmesa: state queries (glGet* in every type, glIsEnabled) and glReadPixels layouts, one source
# built for mygl and for OSMesa, outputs compared.
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)

mygl_tests_reference_exe(state_dump_osmesa state_dump.c)
mygl_tests_add_determinism(state_dump_osmesa_runs state_dump state_dump_osmesa)
if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(state_dump_mygl state_dump.c)
  mygl_tests_add_comparison(state_vs_osmesa state_dump state_dump_osmesa state_dump_mygl)
else()
  mygl_tests_placeholder(state_vs_osmesa)
endif()

# misc_vs_osmesa: draw/read buffer names, hints, colour index and sample coverage state.
mygl_tests_reference_exe(misc_dump_osmesa misc_dump.c)
if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(misc_dump_mygl misc_dump.c)
  mygl_tests_add_comparison(misc_vs_osmesa misc_dump misc_dump_osmesa misc_dump_mygl)
else()
  mygl_tests_placeholder(misc_vs_osmesa)
endif()

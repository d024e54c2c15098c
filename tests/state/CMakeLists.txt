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
# get_audit_vs_osmesa: every GL 1.1 state value in all four glGet variants and glIsEnabled, in the default
#   state, after random state changes, with client state, feedback/selection and a list being compiled.
# attrib_vs_osmesa: glPushAttrib/glPopAttrib errors (overflow, underflow, Begin/End), display lists, eye-space
#   restores and texture rebinding (attrib_dump.c; its seeded part needs -DATTRIB_SEEDS, see there).
foreach(_pair misc_dump:misc get_audit:get_audit attrib_dump:attrib)
  string(REPLACE ":" ";" _pair ${_pair})
  list(GET _pair 0 _src)
  list(GET _pair 1 _test)
  mygl_tests_reference_exe(${_src}_osmesa ${_src}.c)
  if(MYGL_TESTS_HAVE_MYGL)
    mygl_tests_mygl_exe(${_src}_mygl ${_src}.c)
    mygl_tests_add_comparison(${_test}_vs_osmesa ${_src} ${_src}_osmesa ${_src}_mygl)
  else()
    mygl_tests_placeholder(${_test}_vs_osmesa)
  endif()
endforeach()

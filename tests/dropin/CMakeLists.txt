# tests/dropin: an ordinary OSMesa program (dropin.c), built once against the system OSMesa + GLU and once
# against mygl from the same source; dropin_same_output requires the same output from both.
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)

mygl_tests_reference_exe(dropin_osmesa dropin.c)
mygl_tests_add_determinism(dropin_osmesa_runs dropin dropin_osmesa)

if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(dropin_mygl dropin.c)
  mygl_tests_add_comparison(dropin_same_output dropin dropin_osmesa dropin_mygl)
else()
  mygl_tests_placeholder(dropin_same_output)
endif()

# tests/badinput: hostile input (NaN/Inf/huge coordinates, w = 0, odd viewports and buffer sizes, NULL pointers,
# no context, a context destroyed while current, odd OSMesaMakeCurrent arguments). See bad_input.c.
#   bad_input             every case on mygl, each in a child process: no crash, expectations hold
#   bad_input_vs_osmesa   the subset OSMesa survives, compared line by line with OSMesa
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)

mygl_tests_reference_exe(bad_input_cmp_osmesa bad_input.c)
target_compile_definitions(bad_input_cmp_osmesa PRIVATE BAD_INPUT_COMPARABLE=1)
mygl_tests_add_determinism(bad_input_osmesa_runs badinput bad_input_cmp_osmesa)

if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(bad_input_mygl bad_input.c)
  add_test(NAME bad_input COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:bad_input_mygl>
                                  -P ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_input.cmake)
  set_tests_properties(bad_input PROPERTIES TIMEOUT 600 LABELS "mygl")

  mygl_tests_mygl_exe(bad_input_cmp_mygl bad_input.c)
  target_compile_definitions(bad_input_cmp_mygl PRIVATE BAD_INPUT_COMPARABLE=1)
  mygl_tests_add_comparison(bad_input_vs_osmesa badinput bad_input_cmp_osmesa bad_input_cmp_mygl)
else()
  mygl_tests_placeholder(bad_input)
  mygl_tests_placeholder(bad_input_vs_osmesa)
endif()

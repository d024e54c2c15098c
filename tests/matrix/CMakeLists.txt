# tests/matrix: every matrix call (glRotate*, glTranslate*, glScale*, glLoad/MultMatrix*, glPush/PopMatrix,
# glFrustum, glOrtho, gluPerspective, gluLookAt, gluOrtho2D, the stack and matrix queries) compared bit for bit
# between mygl and the reference OSMesa + GLU. One source, matrix_dump.c, built twice.
include(${CMAKE_CURRENT_SOURCE_DIR}/dual_build.cmake)

# The comparer must detect differences, truncated output and crashes.
add_test(NAME compare_outputs_selftest COMMAND ${Python3_EXECUTABLE} ${MYGL_COMPARE_SCRIPT} --selftest)
set_tests_properties(compare_outputs_selftest PROPERTIES LABELS "harness")

# The reference build on its own: runs to completion, twice with identical output.
mygl_tests_reference_exe(matrix_dump_osmesa matrix_dump.c)
mygl_tests_add_determinism(matrix_dump_osmesa_runs matrix matrix_dump_osmesa)

if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(matrix_dump_mygl matrix_dump.c)
  mygl_tests_add_comparison(matrix_vs_osmesa matrix matrix_dump_osmesa matrix_dump_mygl)
else()
  mygl_tests_placeholder(matrix_vs_osmesa)
endif()

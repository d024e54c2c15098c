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

# glRotatef's shortcuts (the vector-built R, the identity-base store) against the plain scalar R and the full
# multiply, bit for bit, on random and special inputs; built from the library's sources directly.
add_executable(matrix_rotate_paths rotate_paths.c
  ${PROJECT_SOURCE_DIR}/mygl/src/state/matrix_math.c
  ${PROJECT_SOURCE_DIR}/mygl/src/state/matrix_rotate.c
  ${PROJECT_SOURCE_DIR}/mygl/src/state/matrix_analyse.c)
target_include_directories(matrix_rotate_paths PRIVATE ${PROJECT_SOURCE_DIR}/mygl/src)
target_compile_definitions(matrix_rotate_paths PRIVATE _GNU_SOURCE)
target_link_libraries(matrix_rotate_paths PRIVATE m)
add_test(NAME matrix_rotate_paths COMMAND matrix_rotate_paths)
set_tests_properties(matrix_rotate_paths PROPERTIES LABELS "mygl" TIMEOUT 300)

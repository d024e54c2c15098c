# tests/errors: GL error behaviour of the matrix calls and of glBegin/glEnd/glGet.
#   errors_vs_osmesa        errors_dump.c built for mygl and for OSMesa, outputs compared line for line
#   errors_expected         GoogleTest on mygl only: the GL-specified values, asserted directly
#   errors_expected_osmesa  the same GoogleTest linked to OSMesa: proves the expectations against the reference
#   errors_dump_osmesa_runs the reference build of the dump runs, twice identically
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)
find_package(GTest REQUIRED)

mygl_tests_reference_exe(errors_dump_osmesa errors_dump.c)
mygl_tests_add_determinism(errors_dump_osmesa_runs errors errors_dump_osmesa)

mygl_tests_reference_exe(errors_expected_osmesa errors_expected.cpp)
target_link_libraries(errors_expected_osmesa PRIVATE GTest::gtest)
add_test(NAME errors_expected_osmesa COMMAND errors_expected_osmesa)
set_tests_properties(errors_expected_osmesa PROPERTIES LABELS "reference" TIMEOUT 300)

if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(errors_dump_mygl errors_dump.c)
  mygl_tests_add_comparison(errors_vs_osmesa errors errors_dump_osmesa errors_dump_mygl)
  mygl_tests_mygl_exe(errors_expected_mygl errors_expected.cpp)
  target_link_libraries(errors_expected_mygl PRIVATE GTest::gtest)
  add_test(NAME errors_expected COMMAND errors_expected_mygl)
  set_tests_properties(errors_expected PROPERTIES LABELS "mygl" TIMEOUT 300)
else()
  mygl_tests_placeholder(errors_vs_osmesa)
  mygl_tests_placeholder(errors_expected)
endif()

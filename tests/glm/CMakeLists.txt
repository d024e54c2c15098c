# tests/glm: mygl's matrices against GLM's for thousands of seeded random inputs (GoogleTest).
#   matrix_vs_glm         linked to mygl only
#   matrix_vs_glm_osmesa  the same test linked to OSMesa: proves the exactness claims and the tolerance on the
#                         reference
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)
find_package(GTest REQUIRED)
find_package(glm CONFIG QUIET)  # header-only; Debian's libglm-dev installs the headers in /usr/include

mygl_tests_reference_exe(matrix_vs_glm_osmesa matrix_vs_glm.cpp)
target_link_libraries(matrix_vs_glm_osmesa PRIVATE GTest::gtest)
add_test(NAME matrix_vs_glm_osmesa COMMAND matrix_vs_glm_osmesa)
set_tests_properties(matrix_vs_glm_osmesa PROPERTIES LABELS "reference" TIMEOUT 300)

if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(matrix_vs_glm_mygl matrix_vs_glm.cpp)
  target_link_libraries(matrix_vs_glm_mygl PRIVATE GTest::gtest)
  add_test(NAME matrix_vs_glm COMMAND matrix_vs_glm_mygl)
  set_tests_properties(matrix_vs_glm PROPERTIES LABELS "mygl" TIMEOUT 300)
else()
  mygl_tests_placeholder(matrix_vs_glm)
endif()

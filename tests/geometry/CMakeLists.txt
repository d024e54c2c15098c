# tests/geometry: the geometry of the rotation derivation, on mygl's glRotatef (GoogleTest).
#   rotation_geometry         linked to mygl only
#   rotation_geometry_osmesa  the same test linked to OSMesa: proves the test and its tolerance on the reference
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)
find_package(GTest REQUIRED)

mygl_tests_reference_exe(rotation_geometry_osmesa rotation_geometry.cpp)
target_link_libraries(rotation_geometry_osmesa PRIVATE GTest::gtest)
add_test(NAME rotation_geometry_osmesa COMMAND rotation_geometry_osmesa)
set_tests_properties(rotation_geometry_osmesa PROPERTIES LABELS "reference" TIMEOUT 300)

if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(rotation_geometry_mygl rotation_geometry.cpp)
  target_link_libraries(rotation_geometry_mygl PRIVATE GTest::gtest)
  add_test(NAME rotation_geometry COMMAND rotation_geometry_mygl)
  set_tests_properties(rotation_geometry PROPERTIES LABELS "mygl" TIMEOUT 300)
else()
  mygl_tests_placeholder(rotation_geometry)
endif()

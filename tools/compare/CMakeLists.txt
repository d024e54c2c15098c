# mygl-compare: pixel-exact comparison of two PNGs, a diff image, and an HTML report over folders.
include(${PROJECT_SOURCE_DIR}/tools/oiio.cmake)
add_executable(mygl-compare main.cpp image_diff.cpp report.cpp scene_table.cpp wide_diff.cpp)
target_link_libraries(mygl-compare PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(mygl-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Known image pairs for mygl-compare's own tests (tests/scenes).
add_executable(mygl-compare-fixtures fixtures.cpp)
target_link_libraries(mygl-compare-fixtures PRIVATE OpenImageIO::OpenImageIO)

# Unit test of the pixel unpacking module (mygl/src/framebuffer/pixel_unpack.c), linked against the
# static library to reach the internal API.
add_executable(test_pixel_unpack test_pixel_unpack.c)
target_include_directories(test_pixel_unpack PRIVATE ${PROJECT_SOURCE_DIR}/mygl/src)
target_link_libraries(test_pixel_unpack PRIVATE mygl_static)
add_test(NAME pixel_unpack COMMAND test_pixel_unpack)

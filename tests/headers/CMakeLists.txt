# Checks mygl's public headers (GL/gl.h, GL/glu.h, GL/osmesa.h) against the
# standard token values and prototypes found in the system's Mesa headers,
# and that they parse as C11 and C++.  Exit code 77 means the system headers
# are not installed, which CTest reports as skipped.
find_package(Python3 COMPONENTS Interpreter REQUIRED)

add_test(NAME header_values
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_header_values.py)

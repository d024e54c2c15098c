# Checks mygl's public headers (GL/gl.h, GL/glu.h, GL/osmesa.h) against the
# standard token values and prototypes found in the system's Mesa headers,
# and that they parse as C11 and C++.  The system headers come with the project's
# dependencies (scripts/install-deps.sh); without them the test fails.
find_package(Python3 COMPONENTS Interpreter REQUIRED)

add_test(NAME header_values
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_header_values.py)

# tests/dropin_binary: ONE binary built against Mesa (system headers, -lOSMesa -lGLU) runs on Mesa and, with
# LD_LIBRARY_PATH=<build>/dropin, on mygl's drop-in libOSMesa.so.8 + libGLU.so.1; the images must be equal.
if(NOT TARGET mygl_dropin_osmesa OR NOT TARGET mygl_dropin_glu)
  return()
endif()
# A sanitizer build's drop-ins need the sanitizer runtime loaded first, which an uninstrumented program
# linked against Mesa (or python3) does not do: these tests run in the plain tree only.
if(MYGL_SANITIZE)
  message(STATUS "${CMAKE_CURRENT_SOURCE_DIR}: skipped in a sanitizer build (MYGL_SANITIZE)")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_executable(dropin_program dropin_program.c)
target_link_libraries(dropin_program PRIVATE PkgConfig::OSMESA PkgConfig::MESA_GLU)
# The drop-ins must exist before the test runs (the program itself does not link them).
add_dependencies(dropin_program mygl_dropin_osmesa mygl_dropin_glu)

add_test(NAME dropin_binary
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_dropin.py
          --program $<TARGET_FILE:dropin_program> --dropin-dir ${MYGL_DROPIN_DIR}
          --outdir ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(dropin_binary PROPERTIES LABELS "mygl;dropin")

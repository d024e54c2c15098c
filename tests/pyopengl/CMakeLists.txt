# pyopengl_dropin: a PyOpenGL script (examples/pyopengl_triangle.py) renders the same picture on Mesa's OSMesa
# and on mygl through the drop-in libOSMesa.so.8 (build/dropin).  PyOpenGL comes from PyPI into a venv
# under the build tree (scripts/pyopengl-venv.sh); without it the test is skipped, not failed.
if(NOT TARGET mygl_dropin_osmesa OR NOT TARGET mygl-compare)
  return()
endif()
# A sanitizer build's drop-ins need the sanitizer runtime loaded first, which an uninstrumented program
# linked against Mesa (or python3) does not do: these tests run in the plain tree only.
if(MYGL_SANITIZE)
  message(STATUS "${CMAKE_CURRENT_SOURCE_DIR}: skipped in a sanitizer build (MYGL_SANITIZE)")
  return()
endif()
add_test(NAME pyopengl_dropin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_pyopengl.sh ${PROJECT_SOURCE_DIR} ${MYGL_DROPIN_DIR}
          $<TARGET_FILE:mygl-compare> ${CMAKE_BINARY_DIR}/pyvenv ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(pyopengl_dropin PROPERTIES LABELS "mygl;dropin;python" SKIP_RETURN_CODE 77 TIMEOUT 300)

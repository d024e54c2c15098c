# Helpers for tests that build ONE source twice: against the reference (system OSMesa + GLU, system headers)
# and against mygl (mygl's own headers, linked to mygl only). mygl and OSMesa export the same symbol names, so
# the two builds are separate executables, run in separate processes and compared by compare_outputs.py.
# Included by tests/matrix, tests/errors, tests/dropin, tests/glm and tests/geometry.
include_guard(DIRECTORY)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(MYGL_COMPARE_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/compare_outputs.py)

# mygl is usable when its target exists and its public headers have been written.
set(MYGL_TESTS_HAVE_MYGL FALSE)
if(TARGET mygl)
  get_target_property(_mygl_src_dir mygl SOURCE_DIR)
  if(EXISTS ${_mygl_src_dir}/include/GL/gl.h AND EXISTS ${_mygl_src_dir}/include/GL/glu.h
     AND EXISTS ${_mygl_src_dir}/include/GL/osmesa.h)
    set(MYGL_TESTS_HAVE_MYGL TRUE)
  endif()
endif()

# Libraries whose presence in the mygl build would make a comparison meaningless (the gl* symbols would come
# from Mesa): checked by compare_outputs.py with ldd before running.
set(MYGL_FORBIDDEN_LIBS --forbid-needed libOSMesa --forbid-needed libGLU --forbid-needed libGL.
                        --forbid-needed libOpenGL --forbid-needed libGLX --forbid-needed libGLdispatch
                        --require-needed libmygl)

# mygl_tests_reference_exe(<target> <sources...>): the build against OSMesa + GLU.
function(mygl_tests_reference_exe tgt)
  add_executable(${tgt} ${ARGN})
  target_link_libraries(${tgt} PRIVATE PkgConfig::MESA_GLU PkgConfig::OSMESA m)
endfunction()

# mygl_tests_mygl_exe(<target> <sources...>): the build against mygl only (its include dir comes first).
function(mygl_tests_mygl_exe tgt)
  add_executable(${tgt} ${ARGN})
  target_link_libraries(${tgt} PRIVATE mygl m)
endfunction()

# mygl_tests_placeholder(<test name>): while mygl cannot be built, the test is still listed, as "Not Run
# (Disabled)", so nobody mistakes its absence for a pass.
function(mygl_tests_placeholder name)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "mygl target or its headers are missing")
  set_tests_properties(${name} PROPERTIES DISABLED TRUE)
  message(STATUS "${name}: mygl (target and include/GL/{gl,glu,osmesa}.h) not available yet; test disabled")
endfunction()

# mygl_tests_add_comparison(<test name> <label> <ref target> <mygl target>)
function(mygl_tests_add_comparison name label ref tst)
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${MYGL_COMPARE_SCRIPT} --name ${label}
                   --ref $<TARGET_FILE:${ref}> --test $<TARGET_FILE:${tst}> ${MYGL_FORBIDDEN_LIBS})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900 LABELS "mygl;vs_osmesa")
endfunction()

# mygl_tests_add_determinism(<test name> <label> <target>): the build runs to completion, twice, identically.
function(mygl_tests_add_determinism name label tgt)
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${MYGL_COMPARE_SCRIPT} --name ${label} --determinism $<TARGET_FILE:${tgt}>)
  set_tests_properties(${name} PROPERTIES TIMEOUT 900 LABELS "harness")
endfunction()

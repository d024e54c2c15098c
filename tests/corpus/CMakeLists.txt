# tests/corpus: one corpus_<name> test per program in corpus/ (docs/glut.md).  Each runs the OSMesa and
# the mygl build of the program offscreen with the same libmyglut options (frames, scripted keys and
# clicks), compares every frame with mygl-compare (0 differing pixels) and the standard output.
# corpus_entry_points checks that libmygl exports every GL 1.1 and GLU 1.3 entry point of Mesa's headers.

# corpus_test(<program> <libmyglut arguments, "|"-separated>)
function(corpus_test name args)
  set(_test corpus_${name})
  if(NOT TARGET corpus_${name}_osmesa)
    message(FATAL_ERROR "tests/corpus: no program corpus/${name}.c")
  endif()
  if(TARGET corpus_${name}_mygl AND TARGET mygl-compare)
    add_test(NAME ${_test}
             COMMAND ${CMAKE_COMMAND} -DREF=$<TARGET_FILE:corpus_${name}_osmesa>
                     -DTST=$<TARGET_FILE:corpus_${name}_mygl> -DLIB=$<TARGET_FILE:mygl> "-DOBJ=$<TARGET_OBJECTS:corpus_${name}_mygl>" -DCOMPARE=$<TARGET_FILE:mygl-compare>
                     -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR}/${name} "-DARGS=${args}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.cmake)
    set_tests_properties(${_test} PROPERTIES LABELS "mygl;vs_osmesa;corpus" TIMEOUT 300)
  else()
    add_test(NAME ${_test} COMMAND ${CMAKE_COMMAND} -E echo "mygl or mygl-compare not built")
    set_tests_properties(${_test} PROPERTIES DISABLED TRUE)
  endif()
  list(APPEND MYGL_CORPUS_TESTED ${name})
  set(MYGL_CORPUS_TESTED ${MYGL_CORPUS_TESTED} PARENT_SCOPE)
endfunction()

set(MYGL_CORPUS_TESTED "")
corpus_test(accum "-keys|<->m<-><-><->a")
corpus_test(alpha "-keys|tt")
corpus_test(checker "-keys|lrm")
corpus_test(fog "-keys|fdf")
corpus_test(gears "-keys|<up><left>z<->")
corpus_test(hud "-keys|+<space>-")
corpus_test(lines2d "-keys|wpsrw")
corpus_test(pick "-keys|<click 30 150><click 90 90><click 200 90><click 150 30>r")
corpus_test(planet "-keys|dddyyDYmm")
corpus_test(polyoff "-keys|tftuU")
corpus_test(quadric "-keys|ns")
corpus_test(reflect "-keys|<left>s<up>s")
corpus_test(robot "-keys|sseeeSfE")
corpus_test(shapes "-keys|s+--")
corpus_test(stroke_text "-keys|rrb")
corpus_test(teapots "-keys|wl")
corpus_test(varray "-keys|wi<->p")

# Every program in corpus/ has a test.
foreach(_p ${MYGL_CORPUS_PROGRAMS})
  if(NOT _p IN_LIST MYGL_CORPUS_TESTED)
    message(FATAL_ERROR "tests/corpus: corpus/${_p}.c has no corpus_test() line")
  endif()
endforeach()

# libmyglut's own behaviour (argument parsing, frame schedule, timers, PNG output), OSMesa build only.
add_executable(myglut_selftest myglut_selftest.c)
target_link_libraries(myglut_selftest PRIVATE myglut_osmesa)
add_test(NAME myglut_selftest
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:myglut_selftest> -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR}/selftest
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_selftest.cmake)
set_tests_properties(myglut_selftest PROPERTIES LABELS "harness;corpus")

if(TARGET mygl)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME corpus_entry_points
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_entry_points.py
                   --lib $<TARGET_FILE:mygl> --gl-h /usr/include/GL/gl.h --glu-h /usr/include/GL/glu.h)
  set_tests_properties(corpus_entry_points PROPERTIES LABELS "mygl;corpus")
endif()

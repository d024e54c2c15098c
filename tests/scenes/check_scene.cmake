# check_scene.cmake — one scene_<name> test: render the scene with scene-runner-mygl and compare it with
# reference_images/<name>.png.  Passes with 0 differing pixels, or at most the scene's max_diff_pixels
# when it carries a written tolerance_reason.
# Usage: cmake -DRUNNER=... -DCOMPARE=... -DSCENE=... -DREFERENCE=... -DOUTDIR=... [-DTYPE=ushort|float]
#        -P check_scene.cmake
# With TYPE the scene is rendered into that buffer type and compared exactly (16-bit PNG or float EXR
# references, mygl-compare reports ulps); the scene's byte tolerance does not carry over: 0 px.
foreach(_v RUNNER COMPARE SCENE REFERENCE OUTDIR)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "check_scene.cmake needs -D${_v}=...")
  endif()
endforeach()

execute_process(COMMAND ${RUNNER} --list OUTPUT_VARIABLE _list RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "${RUNNER} --list failed (${_rc})")
endif()
string(REPLACE ";" "," _list "${_list}")
string(REGEX MATCH "\n${SCENE}\t[^\n]*" _line "\n${_list}")
if(NOT _line)
  message(FATAL_ERROR "scene ${SCENE} is not in the runner's --list")
endif()
string(STRIP "${_line}" _line)
string(REPLACE "\t" ";" _cols "${_line}")
list(GET _cols 4 _tolerance)
list(GET _cols 5 _reason)
if(_tolerance GREATER 0 AND _reason STREQUAL "-")
  message(FATAL_ERROR "scene ${SCENE}: max_diff_pixels ${_tolerance} without a tolerance_reason")
endif()

file(MAKE_DIRECTORY ${OUTDIR})
set(_image ${OUTDIR}/${SCENE}.png)
set(_type_args "")
if(DEFINED TYPE)
  set(_type_args --type ${TYPE})
  set(_tolerance 0)
  if(TYPE STREQUAL "float")
    set(_image ${OUTDIR}/${SCENE}.exr)
  endif()
endif()
execute_process(COMMAND ${RUNNER} ${_type_args} --scene ${SCENE} --out ${_image} RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "scene-runner-mygl failed on ${SCENE}: ${_rc}")
endif()
execute_process(COMMAND ${COMPARE} ${_image} ${REFERENCE} --diff ${OUTDIR}/${SCENE}-diff.png --fail ${_tolerance}
                RESULT_VARIABLE _rc)
if(_tolerance GREATER 0)
  message(STATUS "tolerance ${_tolerance} px: ${_reason}")
endif()
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "scene ${SCENE}: mygl differs from ${REFERENCE} (diff image ${OUTDIR}/${SCENE}-diff.png)")
endif()

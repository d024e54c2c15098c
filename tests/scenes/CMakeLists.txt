# Scene tests: the committed references must still be what the installed OSMesa renders, and mygl must
# render every scene like the reference (0 differing pixels, or the scene's tolerance with its reason).
set(_refs ${PROJECT_SOURCE_DIR}/reference_images)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(_env GALLIUM_OVERRIDE_CPU_CAPS=sse4.1)

# scenes/buffer_type_scenes.txt: a scene name a line (# comments), optionally followed by the only
# buffer type it is kept for; BUFFER_TYPE_SCENES_ushort and _float are the scenes with such references.
file(STRINGS ${PROJECT_SOURCE_DIR}/scenes/buffer_type_scenes.txt _bt_lines)
set(BUFFER_TYPE_SCENES_ushort "")
set(BUFFER_TYPE_SCENES_float "")
foreach(_l ${_bt_lines})
  string(STRIP "${_l}" _l)
  if(_l AND NOT _l MATCHES "^#")
    string(REGEX REPLACE "[ \t]+" ";" _cols "${_l}")
    list(GET _cols 0 _n)
    list(LENGTH _cols _ncols)
    if(NOT _n IN_LIST SCENE_NAMES)
      message(FATAL_ERROR "scenes/buffer_type_scenes.txt names ${_n}, which is not a scene")
    endif()
    set(_types ushort float)
    if(_ncols GREATER 1)
      list(GET _cols 1 _types)
      if(NOT _types MATCHES "^(ushort|float)$")
        message(FATAL_ERROR "scenes/buffer_type_scenes.txt: ${_n}: unknown type ${_types}")
      endif()
    endif()
    foreach(_t ${_types})
      list(APPEND BUFFER_TYPE_SCENES_${_t} ${_n})
    endforeach()
  endif()
endforeach()

if(TARGET scene-runner-osmesa AND TARGET mygl-compare)
  # The ushort and float references must still be what OSMesa renders, exactly.
  add_test(NAME references_buffer_types_match_osmesa
    COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:scene-runner-osmesa> -DCOMPARE=$<TARGET_FILE:mygl-compare>
            -DREFERENCES=${_refs} -DOUTDIR=${_out}/osmesa-types "-DSCENES_ushort=${BUFFER_TYPE_SCENES_ushort}"
            "-DSCENES_float=${BUFFER_TYPE_SCENES_float}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_buffer_type_references.cmake)
  set_tests_properties(references_buffer_types_match_osmesa PROPERTIES ENVIRONMENT ${_env} LABELS scenes)
endif()

if(TARGET scene-runner-osmesa AND TARGET mygl-compare)
  add_test(NAME references_match_osmesa
    COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:scene-runner-osmesa> -DCOMPARE=$<TARGET_FILE:mygl-compare>
            -DREFERENCES=${_refs} -DOUTDIR=${_out}/osmesa -P ${CMAKE_CURRENT_SOURCE_DIR}/check_references.cmake)
  set_tests_properties(references_match_osmesa PROPERTIES ENVIRONMENT ${_env} LABELS scenes)
endif()

if(TARGET scene-runner-mygl AND TARGET mygl-compare)
  foreach(_name ${SCENE_NAMES})
    add_test(NAME scene_${_name}
      COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:scene-runner-mygl> -DCOMPARE=$<TARGET_FILE:mygl-compare>
              -DSCENE=${_name} -DREFERENCE=${_refs}/${_name}.png -DOUTDIR=${_out}/mygl
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_scene.cmake)
    # Three rasterizer threads whatever the machine (rasterize/raster_threads.h): the threaded path
    # must give the reference's pixels too.
    set_tests_properties(scene_${_name} PROPERTIES ENVIRONMENT "${_env};MYGL_NUM_THREADS=3" LABELS "scenes;mygl")
    # The same scene on the scalar reference kernels (MYGL_SIMD=0, rasterize/span_kernels.h), one thread.
    add_test(NAME scene_scalar_${_name}
      COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:scene-runner-mygl> -DCOMPARE=$<TARGET_FILE:mygl-compare>
              -DSCENE=${_name} -DREFERENCE=${_refs}/${_name}.png -DOUTDIR=${_out}/mygl-scalar
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_scene.cmake)
    set_tests_properties(scene_scalar_${_name} PROPERTIES ENVIRONMENT "${_env};MYGL_SIMD=0;MYGL_NUM_THREADS=1"
                         LABELS "scenes;mygl;scalar")
    # And on the AVX2 kernels (MYGL_SIMD=avx2): on a CPU with AVX-512 the default is the 16-lane direct
    # kernel, so the 8-lane one would otherwise go untested there; two threads.
    add_test(NAME scene_avx2_${_name}
      COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:scene-runner-mygl> -DCOMPARE=$<TARGET_FILE:mygl-compare>
              -DSCENE=${_name} -DREFERENCE=${_refs}/${_name}.png -DOUTDIR=${_out}/mygl-avx2
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_scene.cmake)
    set_tests_properties(scene_avx2_${_name} PROPERTIES ENVIRONMENT "${_env};MYGL_SIMD=avx2;MYGL_NUM_THREADS=2"
                         LABELS "scenes;mygl;avx2")
  endforeach()
  # The buffer-type axis: the scenes of scenes/buffer_type_scenes.txt in GL_UNSIGNED_SHORT and GL_FLOAT
  # buffers, compared exactly with reference_images/ushort/<name>.png and reference_images/float/<name>.exr.
  foreach(_type ushort float)
    foreach(_name ${BUFFER_TYPE_SCENES_${_type}})
      set(_ext png)
      if(_type STREQUAL "float")
        set(_ext exr)
      endif()
      add_test(NAME scene_${_type}_${_name}
        COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:scene-runner-mygl> -DCOMPARE=$<TARGET_FILE:mygl-compare>
                -DSCENE=${_name} -DTYPE=${_type} -DREFERENCE=${_refs}/${_type}/${_name}.${_ext}
                -DOUTDIR=${_out}/mygl-${_type} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_scene.cmake)
      # Two rasterizer threads: with the 3 of scene_* and the 1 of scene_scalar_*, every count up to 3 is run.
      set_tests_properties(scene_${_type}_${_name} PROPERTIES ENVIRONMENT "${_env};MYGL_NUM_THREADS=2"
                           LABELS "scenes;mygl;${_type}")
    endforeach()
  endforeach()
  # The mygl runner must run on libmygl alone: no Mesa libGL, libOSMesa or libGLU anywhere in its closure.
  add_test(NAME scene_runner_mygl_links_only_mygl
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:scene-runner-mygl> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_links.cmake)
  set_tests_properties(scene_runner_mygl_links_only_mygl PROPERTIES LABELS "scenes;mygl")
endif()

if(TARGET mygl-compare AND TARGET mygl-compare-fixtures)
  include(${CMAKE_CURRENT_SOURCE_DIR}/compare_tests.cmake)
endif()

# Scene tests: the committed references must still be what the installed OSMesa renders, and mygl must
# render every scene like the reference (0 differing pixels, or the scene's tolerance with its reason).
set(_refs ${PROJECT_SOURCE_DIR}/reference_images)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(_env GALLIUM_OVERRIDE_CPU_CAPS=sse4.1)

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
  endforeach()
  # The mygl runner must run on libmygl alone: no Mesa libGL, libOSMesa or libGLU anywhere in its closure.
  add_test(NAME scene_runner_mygl_links_only_mygl
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:scene-runner-mygl> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_links.cmake)
  set_tests_properties(scene_runner_mygl_links_only_mygl PROPERTIES LABELS "scenes;mygl")
endif()

if(TARGET mygl-compare AND TARGET mygl-compare-fixtures)
  include(${CMAKE_CURRENT_SOURCE_DIR}/compare_tests.cmake)
endif()

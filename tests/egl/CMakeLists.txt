# egl_matches_osmesa: llvmpipe through EGL (scene-runner-egl, a pbuffer) draws OSMesa's pixels for every
# scene, except the measured, explained differences in known_differences.txt.
if(NOT TARGET scene-runner-egl OR NOT TARGET mygl-compare)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME egl_matches_osmesa
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/egl_vs_osmesa.py
          --runner $<TARGET_FILE:scene-runner-egl> --compare $<TARGET_FILE:mygl-compare>
          --references ${PROJECT_SOURCE_DIR}/reference_images --outdir ${CMAKE_CURRENT_BINARY_DIR}/out
          --known ${CMAKE_CURRENT_SOURCE_DIR}/known_differences.txt)
set_tests_properties(egl_matches_osmesa PROPERTIES LABELS "egl;reference" TIMEOUT 600)

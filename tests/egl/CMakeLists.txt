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

# egl_linear_mode: the llvmpipe behaviour that scene-runner-egl's stand-in depth buffer neutralises
# (llvmpipe's linear mode, guard-band clipping, on a pbuffer without depth; see egl_linear_mode.c).
add_executable(egl-linear-mode egl_linear_mode.c)
target_link_libraries(egl-linear-mode PRIVATE PkgConfig::MESA_EGL)
add_test(NAME egl_linear_mode COMMAND egl-linear-mode)
set_tests_properties(egl_linear_mode PROPERTIES LABELS "egl" TIMEOUT 60
  ENVIRONMENT "GALLIUM_OVERRIDE_CPU_CAPS=sse4.1;LIBGL_ALWAYS_SOFTWARE=1;EGL_PLATFORM=surfaceless")

# Scenes: every scenes/<name>.c is one scene, registered by one line SCENE(<name>) in scene_list.h.
# The scene sources are compiled twice, as two OBJECT libraries: once against the system GL/GLU/OSMesa
# headers (scene-runner-osmesa, the oracle) and once against mygl's headers (scene-runner-mygl).
include(${PROJECT_SOURCE_DIR}/tools/oiio.cmake)

file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)

# One file + one line: a scene file missing from scene_list.h would be built but never run.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/scene_list.h _scene_lines REGEX "^SCENE\\(")
set(SCENE_NAMES "")
foreach(_line ${_scene_lines})
  string(REGEX REPLACE "^SCENE\\(([A-Za-z0-9_]+)\\).*" "\\1" _name "${_line}")
  list(APPEND SCENE_NAMES ${_name})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.c)
    message(FATAL_ERROR "scene_list.h names ${_name} but scenes/${_name}.c does not exist")
  endif()
endforeach()
foreach(_src ${SCENE_SOURCES})
  get_filename_component(_name ${_src} NAME_WE)
  if(NOT _name STREQUAL "scene_registry" AND NOT _name IN_LIST SCENE_NAMES)
    message(FATAL_ERROR "scenes/${_name}.c has no SCENE(${_name}) line in scenes/scene_list.h")
  endif()
endforeach()
set(SCENE_NAMES ${SCENE_NAMES} CACHE INTERNAL "every scene, in scene_list.h order")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene_list.h)

set(SCENE_RUNNER_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/runner/scene_runner.cpp)

# --- Oracle: Mesa's OSMesa (llvmpipe) and GLU ------------------------------------------------------------
add_library(scenes_osmesa OBJECT ${SCENE_SOURCES})
target_include_directories(scenes_osmesa PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scenes_osmesa PUBLIC PkgConfig::OSMESA PkgConfig::MESA_GLU)

add_executable(scene-runner-osmesa ${SCENE_RUNNER_SOURCE})
target_link_libraries(scene-runner-osmesa PRIVATE scenes_osmesa OpenImageIO::OpenImageIO)
set_target_properties(scene-runner-osmesa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# --- mygl: the same sources against mygl's own GL/gl.h, GL/glu.h, GL/osmesa.h ----------------------------
# Only when the library target exists and ships its headers (else <GL/gl.h> would silently be the system's).
if(TARGET mygl)
  set(MYGL_HEADER_DIR ${PROJECT_SOURCE_DIR}/mygl/include)
  file(GLOB _mygl_headers CONFIGURE_DEPENDS ${MYGL_HEADER_DIR}/GL/*.h)
  set(_missing "")
  foreach(_h gl.h glu.h osmesa.h)
    if(NOT EXISTS ${MYGL_HEADER_DIR}/GL/${_h})
      list(APPEND _missing GL/${_h})
    endif()
  endforeach()
  if(_missing)
    message(STATUS "scene-runner-mygl: not built yet, mygl/include lacks ${_missing}")
  else()
    add_library(scenes_mygl OBJECT ${SCENE_SOURCES})
    # mygl's include dir first, ahead of anything that could lead to /usr/include/GL.
    target_include_directories(scenes_mygl BEFORE PUBLIC ${MYGL_HEADER_DIR})
    target_include_directories(scenes_mygl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(scenes_mygl PUBLIC mygl)

    add_executable(scene-runner-mygl ${SCENE_RUNNER_SOURCE})
    target_include_directories(scene-runner-mygl BEFORE PRIVATE ${MYGL_HEADER_DIR})
    target_link_libraries(scene-runner-mygl PRIVATE scenes_mygl mygl OpenImageIO::OpenImageIO)
    set_target_properties(scene-runner-mygl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  endif()
endif()

# --- Second reference: llvmpipe through EGL (Mesa 25.1 removed OSMesa) ------------------------------------
# The same scene objects as scene-runner-osmesa (system headers) and the same runner source, whose OSMesa
# calls and glFinish are routed to EGL by runner/egl_osmesa_shim.h (runner/scene_runner_egl.cpp).  Linked with
# libEGL + libOpenGL (GLVND) + Mesa's libGLU, never with libOSMesa.
pkg_check_modules(MESA_EGL IMPORTED_TARGET GLOBAL egl opengl)
if(MESA_EGL_FOUND)
  add_executable(scene-runner-egl runner/scene_runner_egl.cpp runner/egl_osmesa_shim.cpp
                                  $<TARGET_OBJECTS:scenes_osmesa>)
  target_include_directories(scene-runner-egl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/runner)
  target_link_libraries(scene-runner-egl PRIVATE PkgConfig::MESA_EGL PkgConfig::MESA_GLU OpenImageIO::OpenImageIO)
  set_target_properties(scene-runner-egl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
else()
  message(STATUS "scene-runner-egl: not built, pkg-config finds no egl + opengl (install libegl-dev)")
endif()

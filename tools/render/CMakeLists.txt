# mygl-render: one source, built once per backend against that backend's scene objects (scenes/).
include(${PROJECT_SOURCE_DIR}/tools/oiio.cmake)

if(TARGET scenes_mygl)
  add_executable(mygl-render render_main.cpp)
  target_compile_definitions(mygl-render PRIVATE MYGL_RENDER_BACKEND="mygl")
  target_include_directories(mygl-render BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/mygl/include)
  target_link_libraries(mygl-render PRIVATE scenes_mygl mygl OpenImageIO::OpenImageIO)
  set_target_properties(mygl-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()

add_executable(mygl-render-osmesa render_main.cpp)
target_compile_definitions(mygl-render-osmesa PRIVATE MYGL_RENDER_BACKEND="osmesa")
target_link_libraries(mygl-render-osmesa PRIVATE scenes_osmesa OpenImageIO::OpenImageIO)
set_target_properties(mygl-render-osmesa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(TARGET scene-runner-egl)
  add_executable(mygl-render-egl render_main.cpp ${PROJECT_SOURCE_DIR}/scenes/runner/egl_osmesa_shim.cpp
                                 $<TARGET_OBJECTS:scenes_osmesa>)
  target_compile_definitions(mygl-render-egl PRIVATE MYGL_RENDER_BACKEND="egl" MYGL_RENDER_EGL=1)
  target_include_directories(mygl-render-egl PRIVATE ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/scenes/runner)
  target_link_libraries(mygl-render-egl PRIVATE PkgConfig::MESA_EGL PkgConfig::MESA_GLU OpenImageIO::OpenImageIO)
  set_target_properties(mygl-render-egl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()

# The front end execs its siblings: build them with it.
if(TARGET mygl-render)
  add_dependencies(mygl-render mygl-render-osmesa)
  if(TARGET mygl-render-egl)
    add_dependencies(mygl-render mygl-render-egl)
  endif()
endif()

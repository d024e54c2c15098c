# mygl-rotate: glRotatef's matrix derived step by step and compared bit for bit across mygl, OSMesa and GLM.
# rotate_gl.c is built twice: into mygl-rotate (mygl) and into the helper mygl-rotate-osmesa (Mesa), which
# runs as a child process because both libraries export the same gl* names.
add_executable(mygl-rotate rotate_main.cpp rotate_gl.c)
target_include_directories(mygl-rotate BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/mygl/include)
target_link_libraries(mygl-rotate PRIVATE mygl m)
set_target_properties(mygl-rotate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(mygl-rotate-osmesa rotate_osmesa_main.c rotate_gl.c)
target_link_libraries(mygl-rotate-osmesa PRIVATE PkgConfig::OSMESA)
set_target_properties(mygl-rotate-osmesa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(mygl-rotate mygl-rotate-osmesa)

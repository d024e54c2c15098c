# Install layout for consumers of mygl, included by the top-level CMakeLists.txt after mygl/.
#
#   <prefix>/lib/libmygl.so.MAJOR, libmygl.a, <prefix>/include/GL/*.h   (installed by mygl/CMakeLists.txt)
#   <prefix>/lib/cmake/mygl/myglConfig.cmake, myglConfigVersion.cmake, myglTargets*.cmake
#       find_package(mygl) -> imported targets mygl::mygl (shared), mygl::mygl_static, mygl::glu (GLU is
#       inside libmygl: an INTERFACE target that links mygl::mygl) and, once the GLUT layer (glut/,
#       target myglut) exists, mygl::glut
#   <prefix>/lib/pkgconfig/mygl.pc
#       pkg-config --cflags --libs mygl
include(CMakePackageConfigHelpers)

# mygl::glu: GLU lives inside libmygl, so the target is an interface that links mygl.  In the build tree
# the alias mygl::glu works the same way.
add_library(mygl_glu INTERFACE)
target_link_libraries(mygl_glu INTERFACE mygl)
set_target_properties(mygl_glu PROPERTIES EXPORT_NAME glu)
add_library(mygl::glu ALIAS mygl_glu)
install(TARGETS mygl_glu EXPORT myglTargets)

# mygl::glut: the GLUT layer (glut/, target myglut) is written on main; export it when it exists.
if(TARGET myglut)
  set_target_properties(myglut PROPERTIES EXPORT_NAME glut)
  if(NOT TARGET mygl::glut)
    add_library(mygl::glut ALIAS myglut)
  endif()
  install(TARGETS myglut EXPORT myglTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()

set(MYGL_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mygl)

install(EXPORT myglTargets
  NAMESPACE mygl::
  FILE myglTargets.cmake
  DESTINATION ${MYGL_CMAKE_INSTALL_DIR})

configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/myglConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/myglConfig.cmake
  INSTALL_DESTINATION ${MYGL_CMAKE_INSTALL_DIR})

# 0.x: every 0.y shares the soname libmygl.so.0, so SameMajorVersion matches the soname policy.
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/myglConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion)

install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/myglConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/myglConfigVersion.cmake
  DESTINATION ${MYGL_CMAKE_INSTALL_DIR})

# pkg-config file. Its prefix must be the prefix actually installed to, which is only known at
# install time (`cmake --install build --prefix /opt/mygl` overrides CMAKE_INSTALL_PREFIX). So:
# configure time fills in everything but the prefix (left as the placeholder @MYGL_PC_PREFIX@), and
# the install step fills in the prefix, then installs the result like any other file.
foreach(_mygl_kind LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${_mygl_kind}}")
    set(MYGL_PC_${_mygl_kind} "${CMAKE_INSTALL_${_mygl_kind}}")
  elseif(_mygl_kind STREQUAL "LIBDIR")
    set(MYGL_PC_${_mygl_kind} "\${exec_prefix}/${CMAKE_INSTALL_${_mygl_kind}}")
  else()
    set(MYGL_PC_${_mygl_kind} "\${prefix}/${CMAKE_INSTALL_${_mygl_kind}}")
  endif()
endforeach()
set(MYGL_PC_PREFIX "@MYGL_PC_PREFIX@")
configure_file(${CMAKE_CURRENT_LIST_DIR}/mygl.pc.in ${CMAKE_CURRENT_BINARY_DIR}/mygl.pc.template @ONLY)
unset(MYGL_PC_PREFIX)

install(CODE "
  set(MYGL_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  configure_file(\"${CMAKE_CURRENT_BINARY_DIR}/mygl.pc.template\" \"${CMAKE_CURRENT_BINARY_DIR}/mygl.pc\" @ONLY)
")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mygl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

cmake_minimum_required(VERSION 3.25)
project(mygl VERSION 0.1.0 DESCRIPTION "Fixed-function OpenGL 1.x with an OSMesa-compatible context, bit-exact with llvmpipe" LANGUAGES C CXX)

# ---------------------------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------------------------
option(MYGL_BUILD_HARNESS "Build scenes, tools, tests and benchmarks (needs OSMesa, GLU, GLM, OpenImageIO)" ON)
option(MYGL_DROPIN "Also build drop-in libOSMesa.so.8 and libGLU.so.1 from mygl's objects (build/dropin/)" ON)
option(MYGL_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# The oracle is bit-exact: no fused multiply-add contraction, never -ffast-math.  -fno-math-errno (after
# -fno-fast-math, which would turn errno back on) lets lrintf/sqrtf compile to single instructions with
# the same IEEE results (round-to-nearest-even, correctly rounded square root); no errno is read anywhere.
add_compile_options(-ffp-contract=off -fno-fast-math -fno-math-errno)
add_compile_options(-Wall -Wextra)

if(MYGL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

add_subdirectory(mygl)

if(MYGL_DROPIN)
  include(cmake/dropin.cmake)
endif()


if(MYGL_BUILD_HARNESS)
  enable_testing()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(MESA_GLU REQUIRED IMPORTED_TARGET glu)
  foreach(dir glut corpus scenes tools tests bench)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()

# Install layout: CMake package (find_package(mygl): mygl::mygl, mygl::glu, and mygl::glut when the GLUT
# layer is built) and pkg-config file.  Last, so that every exported target exists.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/packaging.cmake)
  include(cmake/packaging.cmake)
endif()

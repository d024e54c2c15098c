# A program outside the mygl tree that uses an installed mygl, as a user's project would.
cmake_minimum_required(VERSION 3.16)
project(mygl_consumer LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)

find_package(mygl REQUIRED)
message(STATUS "mygl ${mygl_VERSION} from ${mygl_DIR}")

add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE mygl::mygl)

add_executable(consumer_static consumer.c)
target_link_libraries(consumer_static PRIVATE mygl::mygl_static)

# mygl::glu: GLU is inside libmygl; the interface target must still give a working link.
add_executable(consumer_glu consumer.c)
target_link_libraries(consumer_glu PRIVATE mygl::glu)
if(TARGET mygl::glut)
  message(STATUS "mygl::glut is available")
endif()

foreach(t consumer consumer_static consumer_glu)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Werror)
endforeach()

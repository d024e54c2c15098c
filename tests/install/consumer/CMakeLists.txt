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

foreach(t consumer consumer_static)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Werror)
endforeach()

# install_consumer: install this build tree into a scratch prefix, then build and run a tiny program
# against the installed copy three ways: find_package(mygl) with mygl::mygl, find_package with
# mygl::mygl_static, and plain cc with pkg-config. Proves the installed headers, libraries,
# CMake package files and mygl.pc work together outside this source tree.
set(_mygl_consumer_env
  "CMAKE_COMMAND=${CMAKE_COMMAND}"
  "MYGL_INSTALL_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}")
if(MYGL_SANITIZE)
  # The installed libmygl.so needs the sanitizer runtimes loaded first: build the consumer the same way.
  list(APPEND _mygl_consumer_env "MYGL_CONSUMER_FLAGS=-fsanitize=address,undefined -fno-omit-frame-pointer")
endif()

add_test(NAME install_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_install_consumer.sh
          ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_C_COMPILER})
set_tests_properties(install_consumer PROPERTIES
  ENVIRONMENT "${_mygl_consumer_env}"
  LABELS "install"
  TIMEOUT 600
  # It runs cmake builds of its own: keep it off the cores the other tests use.
  RUN_SERIAL TRUE)

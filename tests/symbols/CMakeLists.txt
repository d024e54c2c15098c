# exported_symbols: libmygl.so exports only gl*, glu* and OSMesa* names (internals have hidden visibility).
if(TARGET mygl)
  add_test(NAME exported_symbols
           COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:mygl> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
  set_tests_properties(exported_symbols PROPERTIES LABELS "mygl")
endif()

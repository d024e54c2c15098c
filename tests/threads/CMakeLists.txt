# tests/threads: contexts on several threads at once, one current per thread (threads_concurrent.c).
#   threads_concurrent         4 threads render 4 scenes concurrently; each image byte-identical to its
#                              single-threaded rendering
#   threads_concurrent_osmesa  the same program on OSMesa (proves the program itself is sound)
# For ThreadSanitizer, configure a tree with -fsanitize=thread (docs/fuzzing.md, "Threads").
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)
find_package(Threads REQUIRED)

mygl_tests_reference_exe(threads_concurrent_osmesa threads_concurrent.c)
target_link_libraries(threads_concurrent_osmesa PRIVATE Threads::Threads)
add_test(NAME threads_concurrent_osmesa COMMAND threads_concurrent_osmesa)
set_tests_properties(threads_concurrent_osmesa PROPERTIES LABELS "reference" TIMEOUT 600
                     ENVIRONMENT "GALLIUM_OVERRIDE_CPU_CAPS=sse4.1")

if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(threads_concurrent_mygl threads_concurrent.c)
  target_link_libraries(threads_concurrent_mygl PRIVATE Threads::Threads)
  add_test(NAME threads_concurrent COMMAND threads_concurrent_mygl)
  set_tests_properties(threads_concurrent PROPERTIES LABELS "mygl;threads" TIMEOUT 600
                       ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1")
else()
  mygl_tests_placeholder(threads_concurrent)
endif()

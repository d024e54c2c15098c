# tests/threads: contexts on several threads at once, one current per thread (threads_concurrent.c).
#   threads_concurrent         4 threads render 4 scenes concurrently; each image byte-identical to its
#                              single-threaded rendering
#   threads_concurrent_osmesa  the same program on OSMesa (proves the program itself is sound)
#   raster_threads             one context, MYGL_NUM_THREADS 2/3/4/7: identical to one thread (raster_threads.c)
# For ThreadSanitizer, configure a tree with -fsanitize=thread (docs/fuzzing.md, "Threads").
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)
find_package(Threads REQUIRED)

mygl_tests_reference_exe(threads_concurrent_osmesa threads_concurrent.c)
target_link_libraries(threads_concurrent_osmesa PRIVATE Threads::Threads)
add_test(NAME threads_concurrent_osmesa COMMAND threads_concurrent_osmesa)
set_tests_properties(threads_concurrent_osmesa PROPERTIES LABELS "reference" TIMEOUT 600
                     ENVIRONMENT "GALLIUM_OVERRIDE_CPU_CAPS=sse4.1")

# The mygl tests of this folder: <name> runs <name>_mygl built from <name>.c (also under TSan in CI).
#   raster_threads: one context's rasterizer threads (MYGL_NUM_THREADS = 2, 3, 4, 7) give the one-thread
#   colour, depth, stencil and occlusion count byte for byte, and the workers start and stop with it.
foreach(_test threads_concurrent raster_threads)
  if(MYGL_TESTS_HAVE_MYGL)
    mygl_tests_mygl_exe(${_test}_mygl ${_test}.c)
    target_link_libraries(${_test}_mygl PRIVATE Threads::Threads)
    add_test(NAME ${_test} COMMAND ${_test}_mygl)
    set_tests_properties(${_test} PROPERTIES LABELS "mygl;threads" TIMEOUT 600
                         ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1")
  else()
    mygl_tests_placeholder(${_test})
  endif()
endforeach()

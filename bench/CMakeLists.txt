# bench/: performance of mygl against OSMesa on the same workloads (see docs/performance.md).
#
# Every workload is one C source in workloads/ built twice with the project's dual-build helpers
# (tests/matrix/dual_build.cmake): bench_<name>_osmesa against the system OSMesa + GLU, bench_<name>_mygl
# against mygl only (mygl's include dir first).  The mygl build is linked with --warn-unresolved-symbols, so
# a workload that needs an entry point mygl does not have yet (lighting, texturing, display lists) still
# builds — the project build never breaks on it, the link prints "warning: undefined reference to ..." —
# but must not be run (the missing calls would jump to address 0).  run_bench.py compares the undefined
# symbols of the workload's object file (listed in the manifest) with libmygl's exports before running and
# reports the workload as skipped for mygl, naming the missing entry points.
#
# run_bench.py drives everything; bench_manifest.json (generated here) tells it where the executables are.
# Timings are never tests.  The one CTest test, bench_smoke, runs every workload once and checks that both
# builds run and give byte-identical final frames wherever mygl has what the workload needs.
include(${CMAKE_SOURCE_DIR}/tests/matrix/dual_build.cmake)

set(MYGL_BENCH_WORKLOADS cube triangles fill sphere textured gears matrix startup)

set(_manifest_entries "")
foreach(w ${MYGL_BENCH_WORKLOADS})
  mygl_tests_reference_exe(bench_${w}_osmesa workloads/${w}.c)
  target_include_directories(bench_${w}_osmesa PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/harness)
  set(_mygl_path "")
  set(_mygl_objects "")
  if(MYGL_TESTS_HAVE_MYGL)
    mygl_tests_mygl_exe(bench_${w}_mygl workloads/${w}.c)
    target_include_directories(bench_${w}_mygl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/harness)
    target_link_options(bench_${w}_mygl PRIVATE -Wl,--warn-unresolved-symbols)
    set(_mygl_path "$<TARGET_FILE:bench_${w}_mygl>")
    set(_mygl_objects "$<JOIN:$<TARGET_OBJECTS:bench_${w}_mygl>,\",\">")
  endif()
  list(APPEND _manifest_entries
       "    \"${w}\": {\"osmesa\": \"$<TARGET_FILE:bench_${w}_osmesa>\", \"mygl\": \"${_mygl_path}\", \"mygl_objects\": [\"${_mygl_objects}\"]}")
endforeach()
list(JOIN _manifest_entries ",\n" _manifest_workloads)

# The matrix workload next to a plain maths library.
find_package(glm CONFIG QUIET)
add_executable(bench_matrix_glm glm_rotate.cpp)
target_compile_options(bench_matrix_glm PRIVATE -O2)
if(TARGET glm::glm)
  target_link_libraries(bench_matrix_glm PRIVATE glm::glm)
endif()

# Google Benchmark micro-benchmarks (mygl alone; the OSMesa build of the same source for context).
find_package(benchmark QUIET)
set(_micro_mygl "")
set(_micro_osmesa "")
if(benchmark_FOUND)
  mygl_tests_reference_exe(bench_micro_osmesa micro/micro.cpp)
  target_link_libraries(bench_micro_osmesa PRIVATE benchmark::benchmark)
  set(_micro_osmesa "$<TARGET_FILE:bench_micro_osmesa>")
  if(MYGL_TESTS_HAVE_MYGL)
    mygl_tests_mygl_exe(bench_micro_mygl micro/micro.cpp)
    target_link_libraries(bench_micro_mygl PRIVATE benchmark::benchmark)
    set(_micro_mygl "$<TARGET_FILE:bench_micro_mygl>")
  endif()
else()
  message(STATUS "bench: Google Benchmark (libbenchmark-dev) not found; micro-benchmarks not built")
endif()

set(_libmygl "")
if(MYGL_TESTS_HAVE_MYGL)
  set(_libmygl "$<TARGET_FILE:mygl>")
endif()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bench_manifest.json CONTENT "{
  \"libmygl\": \"${_libmygl}\",
  \"glm\": \"$<TARGET_FILE:bench_matrix_glm>\",
  \"micro\": {\"mygl\": \"${_micro_mygl}\", \"osmesa\": \"${_micro_osmesa}\"},
  \"workloads\": {
${_manifest_workloads}
  }
}
")

add_test(NAME bench_smoke
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_bench.py
                 --manifest ${CMAKE_CURRENT_BINARY_DIR}/bench_manifest.json --smoke)
set_tests_properties(bench_smoke PROPERTIES LABELS "bench;mygl;vs_osmesa" TIMEOUT 600)

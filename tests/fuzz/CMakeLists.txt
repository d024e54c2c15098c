# tests/fuzz: differential fuzzing against OSMesa, and a libFuzzer target on mygl (docs/fuzzing.md).
#   fuzz_vs_osmesa_short  300 generated call sequences run on mygl and on OSMesa + GLU, compared (error sequence,
#                         queried state, image and depth digests); divergences are reduced (ddmin) and printed
#   fuzz_regressions      the reduced call lists in regressions/*.calls, each must agree
#   libfuzzer_short       libfuzzer_mygl -runs=20000 (clang, -fsanitize=fuzzer,address,undefined)
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)

# Divergences that are known mygl bugs, left out of the passing runs (each one is listed, with its cause and a
# reduced reproducer in regressions/known/, in docs/fuzzing.md). Remove a flag when its bug is fixed.
set(MYGL_FUZZ_KNOWN_OFF
    --disable render_mode       # known 1: glClear in GL_SELECT / GL_FEEDBACK mode clears
    --disable provoking_first   # known 2: flat shading ignores GL_FIRST_VERTEX_CONVENTION
    --disable read_depth        # known 4: glReadPixels(GL_DEPTH_COMPONENT, bad type) without depth buffer: error order
    --disable lines_points      # known L2: lines read the uninitialised span.stipple (UBSan/ASan trees fail)
    --disable read_bitmap       # known 3: glReadPixels(type GL_BITMAP) gives GL_INVALID_OPERATION
    --disable draw_error_order  # known 5: count < 0 with a bad mode/type: GL_INVALID_ENUM, Mesa GL_INVALID_VALUE
    --disable nonfinite_coords  # known 6: NaN / Inf / huge vertex coordinates rasterize differently
    --disable nonfinite_matrix  # known 7: NaN / Inf matrix arguments give other matrix bits
    --disable nonfinite_colors  # known 8: a NaN colour component is written as 255, llvmpipe writes 0
    --disable read_badformat    # Mesa quirk, not a mygl bug: unknown format gives INVALID_OPERATION
    CACHE INTERNAL "")
# The same for the libFuzzer target (comma-separated, passed as MYGL_FUZZ_DISABLE).
set(MYGL_LIBFUZZER_KNOWN_OFF
    "lines_points"              # known L1: NaN/Inf point and line window coordinates converted to int (UB,
                                # rasterize/line.h:23); known L2: lines read the uninitialised span.stipple
    CACHE INTERNAL "")
set(MYGL_FUZZ_EXTRA_OFF "" CACHE STRING "More generator options for fuzz_vs_osmesa_short (e.g. --disable prim)")
set(_fuzz_off ${MYGL_FUZZ_KNOWN_OFF} ${MYGL_FUZZ_EXTRA_OFF})

set(_fuzz_sources fuzz_gen.c fuzz_main.c)
mygl_tests_reference_exe(fuzz_run_osmesa ${_fuzz_sources})

if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(fuzz_run_mygl ${_fuzz_sources})
  set(_driver ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_driver.py
              --ref $<TARGET_FILE:fuzz_run_osmesa> --test $<TARGET_FILE:fuzz_run_mygl>)
  add_test(NAME fuzz_vs_osmesa_short
           COMMAND ${_driver} --seeds 0 300 --reduce 3 --out ${CMAKE_CURRENT_BINARY_DIR}/reduced -- ${_fuzz_off})
  set_tests_properties(fuzz_vs_osmesa_short PROPERTIES TIMEOUT 1200 LABELS "mygl;vs_osmesa;fuzz")

  file(GLOB _fuzz_regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.calls)
  if(_fuzz_regressions)
    add_test(NAME fuzz_regressions COMMAND ${_driver} --calls ${_fuzz_regressions})
    set_tests_properties(fuzz_regressions PROPERTIES TIMEOUT 600 LABELS "mygl;vs_osmesa;fuzz")
  endif()
else()
  mygl_tests_placeholder(fuzz_vs_osmesa_short)
endif()

# ---------------------------------------------------------------------------------------------------------------
# libFuzzer: mygl built a second time by clang with -fsanitize=fuzzer-no-link,address,undefined (a nested build of
# this source tree with MYGL_BUILD_HARNESS=OFF, so it follows mygl's own build rules, generated sources included),
# its static library linked into the fuzzer, whatever compiler the project itself uses.
# ---------------------------------------------------------------------------------------------------------------
option(MYGL_LIBFUZZER "Build the libFuzzer target (needs clang with the fuzzer runtime)" ON)
if(MYGL_LIBFUZZER AND MYGL_TESTS_HAVE_MYGL)
  find_program(MYGL_FUZZ_CLANG NAMES clang-14 clang DOC "clang with -fsanitize=fuzzer for libfuzzer_short")
  set(_fuzz_ok FALSE)
  if(MYGL_FUZZ_CLANG)
    set(_probe ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe.c)
    file(WRITE ${_probe} "#include <stddef.h>\n#include <stdint.h>\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }\n")
    execute_process(COMMAND ${MYGL_FUZZ_CLANG} -fsanitize=fuzzer,address,undefined ${_probe}
                            -o ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe
                    RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(_fuzz_ok TRUE)
    endif()
  endif()
  if(_fuzz_ok)
    include(ExternalProject)
    set(_sanitize "-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
    set(_clang_dir ${CMAKE_CURRENT_BINARY_DIR}/mygl-clang)
    set(_clang_lib ${_clang_dir}/mygl/libmygl.a)
    ExternalProject_Add(mygl_clang_fuzz
      SOURCE_DIR ${PROJECT_SOURCE_DIR}
      BINARY_DIR ${_clang_dir}
      CMAKE_ARGS -DCMAKE_C_COMPILER=${MYGL_FUZZ_CLANG} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMYGL_BUILD_HARNESS=OFF -DCMAKE_C_FLAGS=${_sanitize}
      BUILD_COMMAND ${CMAKE_COMMAND} --build ${_clang_dir} --target mygl_static
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON
      BUILD_BYPRODUCTS ${_clang_lib})
    get_target_property(_mygl_dir mygl SOURCE_DIR)
    set(_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_mygl)
    add_custom_command(
      OUTPUT ${_fuzzer}
      COMMAND ${MYGL_FUZZ_CLANG} -std=c11 -g -O1 -ffp-contract=off -fno-omit-frame-pointer
              -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I${_mygl_dir}/include
              ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_gen.c ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_libfuzzer.c ${_clang_lib}
              -o ${_fuzzer} -lm -lpthread -ldl
      DEPENDS mygl_clang_fuzz ${_clang_lib} fuzz_gen.c fuzz_gen.h fuzz_libfuzzer.c
      COMMENT "Linking the libFuzzer target libfuzzer_mygl"
      VERBATIM)
    add_custom_target(libfuzzer_mygl_build ALL DEPENDS ${_fuzzer})
    add_test(NAME libfuzzer_short
             COMMAND ${_fuzzer} -runs=20000 -seed=1 -max_len=4096 -len_control=0 -timeout=20 -rss_limit_mb=4096
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/libfuzzer-)
    set_tests_properties(libfuzzer_short PROPERTIES TIMEOUT 1200 LABELS "mygl;fuzz"
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;MYGL_FUZZ_DISABLE=${MYGL_LIBFUZZER_KNOWN_OFF}")
  else()
    message(WARNING "tests/fuzz: no clang with -fsanitize=fuzzer found (clang-14 and libclang-rt-14-dev, installed "
                    "by scripts/install-deps.sh): the libFuzzer target and the test libfuzzer_short are not defined")
  endif()
endif()

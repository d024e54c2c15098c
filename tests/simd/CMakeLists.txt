# tests/simd: the SIMD span kernels (mygl/src/rasterize/span_simd.c, span_avx2.c, span_avx512.c) against their scalar reference
# (span_kernels.c) on seeded random inputs, including special values: identical bits required.
add_executable(simd_kernels_identical simd_kernels.c
  ${PROJECT_SOURCE_DIR}/mygl/src/rasterize/span_kernels.c
  ${PROJECT_SOURCE_DIR}/mygl/src/rasterize/span_simd.c
  ${PROJECT_SOURCE_DIR}/mygl/src/rasterize/span_avx2.c
  ${PROJECT_SOURCE_DIR}/mygl/src/rasterize/span_avx512.c)
target_include_directories(simd_kernels_identical PRIVATE ${PROJECT_SOURCE_DIR}/mygl/src)
add_test(NAME simd_kernels_identical COMMAND simd_kernels_identical)
set_tests_properties(simd_kernels_identical PROPERTIES LABELS "mygl" TIMEOUT 300)

# mygl-compare's own tests, on image pairs with known differences written by mygl-compare-fixtures.
set(_fx ${CMAKE_CURRENT_BINARY_DIR}/compare-fixtures)
add_test(NAME compare_fixtures COMMAND ${CMAKE_COMMAND} -E make_directory ${_fx})
add_test(NAME compare_fixtures_write COMMAND mygl-compare-fixtures ${_fx})
set_tests_properties(compare_fixtures PROPERTIES FIXTURES_SETUP compare_fx_dir LABELS compare)
set_tests_properties(compare_fixtures_write PROPERTIES FIXTURES_REQUIRED compare_fx_dir FIXTURES_SETUP compare_fx
                     LABELS compare)

# name, expected exit code, regex the output must match, then the arguments.
function(compare_test name code regex)
  add_test(NAME compare_${name}
    COMMAND ${CMAKE_COMMAND} -DCODE=${code} -DREGEX=${regex} -P ${PROJECT_SOURCE_DIR}/tests/tools/expect_tool.cmake
            $<TARGET_FILE:mygl-compare> ${ARGN})
  set_tests_properties(compare_${name} PROPERTIES FIXTURES_REQUIRED compare_fx LABELS compare)
endfunction()

compare_test(identical 0 "differing pixels: +0 " ${_fx}/base.png ${_fx}/same.png)
compare_test(one_pixel 1 "differing pixels: +1 .*pixels with delta>1: 0" ${_fx}/base.png ${_fx}/one_delta1.png
             --diff ${_fx}/one-diff.png)
compare_test(one_pixel_allowed 0 "PASS" ${_fx}/base.png ${_fx}/one_delta1.png --fail 1)
compare_test(under_alpha0 1 "differing pixels: +1 .*max channel delta: +16 " ${_fx}/base.png ${_fx}/alpha0.png)
compare_test(counts 1 "differing pixels: +2 .*max channel delta: +200 at \\(40, 30\\).*delta>1: 1" ${_fx}/base.png
             ${_fx}/two.png)
compare_test(size_mismatch 1 "sizes differ" ${_fx}/base.png ${_fx}/small.png)
compare_test(unreadable 2 "cannot read" ${_fx}/base.png ${_fx}/no-such-file.png)
compare_test(bad_args 2 "needs two images" ${_fx}/base.png)
compare_test(report 1 "b +FAIL .*1 of 2 scenes within tolerance.*index.html" --report ${_fx}/report
             --mygl ${_fx}/report-mygl --reference ${_fx}/report-ref)
compare_test(report_tolerance 0 "b +PASS .*known 1-px rounding.*2 of 2 scenes" --report ${_fx}/report-tol
             --mygl ${_fx}/report-mygl --reference ${_fx}/report-ref --scenes-list ${_fx}/list-tolerance.tsv)
compare_test(report_tolerance_needs_reason 1 "b +ERROR .*without a written reason" --report ${_fx}/report-nr
             --mygl ${_fx}/report-mygl --reference ${_fx}/report-ref --scenes-list ${_fx}/list-noreason.tsv)
# 16-bit and float images: compared exactly, sizes in ulps and as values.
compare_test(float_identical 0 "compared exactly.*differing pixels: +0 .*0 ulps" ${_fx}/float_base.exr
             ${_fx}/float_same.exr)
compare_test(float_one_ulp 1 "differing pixels: +1 .*max difference: +1 ulps at \\(2, 3\\).*max abs difference 5.96046448e-08"
             ${_fx}/float_base.exr ${_fx}/float_ulp.exr)
compare_test(float_far 1 "differing pixels: +2 .*at \\(5, 4\\).*max abs difference 0.5" ${_fx}/float_base.exr
             ${_fx}/float_far.exr)
compare_test(float_far_allowed 0 "PASS" ${_fx}/float_base.exr ${_fx}/float_far.exr --fail 2)
compare_test(ushort_steps 1 "16-bit.*differing pixels: +2 .*max difference: +300 ulps at \\(7, 2\\)" ${_fx}/ushort_base.png
             ${_fx}/ushort_steps.png)
compare_test(float_vs_ushort 1 "channel types differ" ${_fx}/float_base.exr ${_fx}/ushort_base.png)

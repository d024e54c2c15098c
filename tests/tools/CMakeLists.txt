# Tests of the command-line tools: mygl-rotate, mygl-render and mygl-compare's thresholds and heat map.
# Each: exit code + output regex; errors must be one line on stderr with a non-zero exit code.
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_tool.cmake)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${_out})

# tool_test(<name> <exit code> <regex> [ONE_LINE] COMMAND <tool> <args...>)
function(tool_test name code regex)
  cmake_parse_arguments(T "ONE_LINE" "" "COMMAND" ${ARGN})
  set(_one 0)
  if(T_ONE_LINE)
    set(_one 1)
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCODE=${code} -DREGEX=${regex} -DONE_LINE=${_one} -P ${_expect} ${T_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS tools ENVIRONMENT GALLIUM_OVERRIDE_CPU_CAPS=sse4.1)
endfunction()

if(TARGET mygl-rotate)
  tool_test(rotate_30_1_2_3 0
    "Step 1.*u = \\(x, y, z\\) / \\|\\.\\.\\| += \\( 0\\.267261237,  0\\.534522474,  0\\.801783681\\).*v = e_x.*v_perp = v - v_par.*w = u x v.*-> column 0 of R.*-> column 2 of R.*3f6026fe bec37514 3e978964 00000000.*OSMesa \\(Mesa.*GLM.*mygl +vs OSMesa: 0 of 16 elements differ.*result: mygl is bit-identical to OSMesa"
    COMMAND $<TARGET_FILE:mygl-rotate> 30 1 2 3)
  tool_test(rotate_help 0 "usage: mygl-rotate ANGLE X Y Z" COMMAND $<TARGET_FILE:mygl-rotate> --help)
  tool_test(rotate_too_few_args 2 "^mygl-rotate: needs exactly four numbers" ONE_LINE
    COMMAND $<TARGET_FILE:mygl-rotate> 30 1 2)
  tool_test(rotate_not_a_number 2 "^mygl-rotate: 'y' is not a finite number" ONE_LINE
    COMMAND $<TARGET_FILE:mygl-rotate> 30 1 y 3)
  tool_test(rotate_zero_axis 0 "shorter than 1e-4.*mygl +vs OSMesa: 0 of 16" COMMAND $<TARGET_FILE:mygl-rotate> 45 0 0 0)
endif()

if(TARGET mygl-render)
  set(_ref ${PROJECT_SOURCE_DIR}/reference_images/prim_triangles.png)
  tool_test(render_help 0 "usage: mygl-render" COMMAND $<TARGET_FILE:mygl-render> --help)
  tool_test(render_mygl_png 0 "^$" COMMAND $<TARGET_FILE:mygl-render> --scene prim_triangles --out ${_out}/mygl.png)
  tool_test(render_osmesa_tiff 0 "^$"
    COMMAND $<TARGET_FILE:mygl-render> --backend osmesa --scene prim_triangles --out ${_out}/osmesa.tif)
  tool_test(render_mygl_exr 0 "^$" COMMAND $<TARGET_FILE:mygl-render> --scene prim_triangles --out ${_out}/mygl.exr)
  set_tests_properties(render_mygl_png render_osmesa_tiff render_mygl_exr PROPERTIES FIXTURES_SETUP render_out)
  if(TARGET mygl-compare)
    # PNG and TIFF keep the bytes: both equal the reference.
    tool_test(render_png_matches_reference 0 "differing pixels: +0 "
      COMMAND $<TARGET_FILE:mygl-compare> ${_ref} ${_out}/mygl.png)
    tool_test(render_tiff_matches_reference 0 "differing pixels: +0 "
      COMMAND $<TARGET_FILE:mygl-compare> ${_ref} ${_out}/osmesa.tif)
    set_tests_properties(render_png_matches_reference render_tiff_matches_reference PROPERTIES
      FIXTURES_REQUIRED render_out)
  endif()
  tool_test(render_all_progress 0 "\\[  1/[0-9]+\\].*100% .*scenes with mygl into .*, 0 failed"
    COMMAND $<TARGET_FILE:mygl-render> --all --outdir ${_out}/all --ext tif)
  tool_test(render_bad_backend 2 "^mygl-render: unknown backend 'vulkan'" ONE_LINE
    COMMAND $<TARGET_FILE:mygl-render> --backend vulkan --scene prim_triangles --out ${_out}/x.png)
  tool_test(render_bad_extension 2 "^mygl-render: unsupported output extension '.bmp'" ONE_LINE
    COMMAND $<TARGET_FILE:mygl-render> --scene prim_triangles --out ${_out}/x.bmp)
  tool_test(render_unknown_scene 2 "^mygl-render: no scene named 'nope'" ONE_LINE
    COMMAND $<TARGET_FILE:mygl-render> --scene nope --out ${_out}/x.png)
  tool_test(render_unknown_option 2 "^mygl-render: unknown argument '--fast'" ONE_LINE
    COMMAND $<TARGET_FILE:mygl-render> --fast)
  tool_test(render_unwritable 1 "^mygl-render: scene prim_triangles: cannot write" ONE_LINE
    COMMAND $<TARGET_FILE:mygl-render> --scene prim_triangles --out /nonexistent-dir/x.png)
endif()

if(TARGET mygl-compare AND TARGET mygl-compare-fixtures)
  # The fixtures of tests/scenes/compare_tests.cmake: two.png differs from base.png in 2 pixels.
  set(_fx ${PROJECT_BINARY_DIR}/tests/scenes/compare-fixtures)
  tool_test(compare_failpercent_pass 0 "differing pixels: +2 .*result: +PASS"
    COMMAND $<TARGET_FILE:mygl-compare> ${_fx}/base.png ${_fx}/two.png --failpercent 50)
  tool_test(compare_failpercent_fail 1 "result: +FAIL \\(2 > 0 allowed\\)"
    COMMAND $<TARGET_FILE:mygl-compare> ${_fx}/base.png ${_fx}/two.png --failpercent 0.0001)
  tool_test(compare_warn 0 "result: +WARN \\(2 <= 5 allowed\\)"
    COMMAND $<TARGET_FILE:mygl-compare> ${_fx}/base.png ${_fx}/two.png --fail 5 --warn 1)
  tool_test(compare_warn_not_reached 0 "result: +PASS"
    COMMAND $<TARGET_FILE:mygl-compare> ${_fx}/base.png ${_fx}/two.png --fail 5 --warn 2)
  tool_test(compare_heatmap 1 "heat map: +.*heat\\.png"
    COMMAND $<TARGET_FILE:mygl-compare> ${_fx}/base.png ${_fx}/two.png --heatmap ${_out}/heat.png)
  tool_test(compare_bad_percent 2 "^mygl-compare: --failpercent needs a percentage 0\\.\\.100, not '200'" ONE_LINE
    COMMAND $<TARGET_FILE:mygl-compare> ${_fx}/base.png ${_fx}/two.png --failpercent 200)
  tool_test(compare_bad_warn 2 "^mygl-compare: --warn needs a count >= 0, not 'x'" ONE_LINE
    COMMAND $<TARGET_FILE:mygl-compare> ${_fx}/base.png ${_fx}/two.png --warn x)
  set_tests_properties(compare_failpercent_pass compare_failpercent_fail compare_warn compare_warn_not_reached
    compare_heatmap PROPERTIES FIXTURES_REQUIRED compare_fx)
endif()

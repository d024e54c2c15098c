# GLU tests: call-recording comparisons with Mesa's GLU 9.0.2, tessellator coverage, unit tests.
add_executable(glu_compare_logs compare_logs.c)

# One source, two programs: against Mesa's libGLU and against libmygl.  The programs define the GL
# entry points themselves (glu_call_log.h) and export them, so both GLU libraries' calls land there.
function(glu_log_pair name)
  add_executable(${name}_mesa ${name}.c)
  target_link_libraries(${name}_mesa PRIVATE PkgConfig::MESA_GLU m)
  add_executable(${name}_mygl ${name}.c)
  target_link_libraries(${name}_mygl PRIVATE mygl m)
  set_target_properties(${name}_mesa ${name}_mygl PROPERTIES ENABLE_EXPORTS ON)
endfunction()

glu_log_pair(glu_quadrics_log)
add_test(NAME glu_quadrics_vs_mesa
  COMMAND glu_compare_logs $<TARGET_FILE:glu_quadrics_log_mesa> $<TARGET_FILE:glu_quadrics_log_mygl>)

glu_log_pair(glu_misc_log)
add_test(NAME glu_misc_vs_mesa
  COMMAND glu_compare_logs $<TARGET_FILE:glu_misc_log_mesa> $<TARGET_FILE:glu_misc_log_mygl>)

# The tessellator: coverage of the triangles (and boundary loops) compared with Mesa's GLU, plus the
# API behaviour (errors, properties, _DATA callbacks).
glu_log_pair(glu_tess_cover)
add_test(NAME glu_tess_coverage_vs_mesa
  COMMAND glu_compare_logs $<TARGET_FILE:glu_tess_cover_mesa> $<TARGET_FILE:glu_tess_cover_mygl>)

# NURBS: property defaults and validation, error codes (compared with Mesa's GLU); evaluation and
# trimming (mygl only: the tessellation is our own, docs/glu.md).
glu_log_pair(glu_nurbs_errors_log)
add_test(NAME glu_nurbs_errors_vs_mesa
  COMMAND glu_compare_logs $<TARGET_FILE:glu_nurbs_errors_log_mesa> $<TARGET_FILE:glu_nurbs_errors_log_mygl>)
add_executable(glu_nurbs_eval glu_nurbs_eval.c)
target_link_libraries(glu_nurbs_eval PRIVATE mygl m)
add_test(NAME glu_nurbs_eval COMMAND glu_nurbs_eval)

set_tests_properties(glu_quadrics_vs_mesa glu_misc_vs_mesa glu_nurbs_errors_vs_mesa glu_nurbs_eval
  PROPERTIES TIMEOUT 300)
# ~15 s in a release build, a few minutes under AddressSanitizer
set_tests_properties(glu_tess_coverage_vs_mesa PROPERTIES TIMEOUT 1200)
add_executable(glu_tess_winding glu_tess_winding.c)
target_link_libraries(glu_tess_winding PRIVATE mygl m)
add_test(NAME glu_tess_winding COMMAND glu_tess_winding)

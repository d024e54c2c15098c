# eval_vs_osmesa: evaluators (glMap1/2, glEvalCoord, glEvalPoint, glMapGrid, glEvalMesh, glGetMap and the
# evaluator state) read back through GL_FEEDBACK; one source built for mygl and for OSMesa, every feedback
# float compared bit for bit.
include(${CMAKE_CURRENT_SOURCE_DIR}/../matrix/dual_build.cmake)

mygl_tests_reference_exe(eval_dump_osmesa eval_dump.c)
mygl_tests_add_determinism(eval_dump_osmesa_runs eval_dump eval_dump_osmesa)
if(MYGL_TESTS_HAVE_MYGL)
  mygl_tests_mygl_exe(eval_dump_mygl eval_dump.c)
  mygl_tests_add_comparison(eval_vs_osmesa eval_dump eval_dump_osmesa eval_dump_mygl)
else()
  mygl_tests_placeholder(eval_vs_osmesa)
endif()

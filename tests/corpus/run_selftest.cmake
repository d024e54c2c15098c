# run_selftest.cmake — runs myglut_selftest with scripted events and checks its log and its frames.
set(ENV{GALLIUM_OVERRIDE_CPU_CAPS} sse4.1)
file(REMOVE_RECURSE ${OUTDIR})
execute_process(COMMAND ${EXE} -frames 7 keep1 -keys "r<up><-><click 5 7>Aq" -out ${OUTDIR} keep2 -size 40x30
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "myglut_selftest failed: ${rc}\n${out}")
endif()
set(expected "argc 3: [prog] [keep1] [keep2]
size 40 30 depth 24 stencil 8 double 1 accum 0
bitmap widths 8 9 heights 13 15 stroke 120 80
reshape 40 30 at frame 0
visibility 1
display frame 0
key 114 at 0,0 frame 1 mod 0
timer 1 at 16 ms
display frame 1
special 101 at 0,0 frame 2
timer 4 at 32 ms
timer 2 at 48 ms
timer 3 at 48 ms
mouse 0 down at 5,7 frame 4
mouse 0 up at 5,7 frame 4
key 65 at 5,7 frame 5 mod 1
key 113 at 5,7 frame 6 mod 0
main loop returned after 6 idles, frame 7
")
if(NOT out STREQUAL expected)
  message(FATAL_ERROR "log differs.\n--- expected\n${expected}--- got\n${out}")
endif()
file(GLOB frames RELATIVE ${OUTDIR} ${OUTDIR}/*.png)
list(SORT frames)
set(want frame_0000.png frame_0001.png frame_0002.png frame_0003.png frame_0004.png frame_0005.png)
if(NOT frames STREQUAL want)
  message(FATAL_ERROR "frames written: ${frames}, expected ${want}")
endif()
message(STATUS "myglut_selftest: log and frames as expected")

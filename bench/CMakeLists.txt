# Google Benchmark binaries: built with SAFETRACK_BUILD_BENCHMARKS, never run
# by ctest. cec_benchmark times the CEC solve per step; cec_quality_benchmark
# reports its tracking quality over seeds 1-20; safety_benchmark drives cec
# and gpi from 1,000 random collision-free starts.
foreach(bench cec_benchmark cec_quality_benchmark safety_benchmark)
  add_executable(${bench} ${bench}.cc)
  target_compile_options(${bench} PRIVATE ${SAFETRACK_WARNINGS})
  target_link_libraries(${bench} PRIVATE safetrack_core benchmark::benchmark)
endforeach()

# render_benchmark times drawing and GIF encoding of the default run.
add_executable(render_benchmark render_benchmark.cc)
target_compile_options(render_benchmark PRIVATE ${SAFETRACK_WARNINGS})
target_link_libraries(render_benchmark PRIVATE safetrack_render
  benchmark::benchmark)

# gpi_benchmark: the GPI solve on the report grid and one iteration on the
# large default grid, and the GPI controller's tracking over seeds 1-20.
add_executable(gpi_benchmark gpi_benchmark.cc)
target_compile_options(gpi_benchmark PRIVATE ${SAFETRACK_WARNINGS})
target_compile_definitions(gpi_benchmark PRIVATE
  SAFETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(gpi_benchmark PRIVATE safetrack_core
  benchmark::benchmark)

# gl_benchmark: the 3D view per frame (with and without multisampling, OSMesa
# and EGL) and the whole 240-step animation at 800 x 800 with GIF encoding.
if(SAFETRACK_GL)
  add_executable(gl_benchmark gl_benchmark.cc)
  target_compile_options(gl_benchmark PRIVATE ${SAFETRACK_WARNINGS})
  target_link_libraries(gl_benchmark PRIVATE safetrack_gl
    benchmark::benchmark)
endif()

graspsim_add_benchmark(bench_render SOURCES bench_render.cpp LIBS graspsim::render)

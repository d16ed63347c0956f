# Google Benchmark programs, one folder per module; built, never run by ctest (speed targets are measured by hand).
add_subdirectory(objects)
add_subdirectory(quality)
add_subdirectory(planning)
add_subdirectory(robots)
add_subdirectory(sim)
add_subdirectory(render)

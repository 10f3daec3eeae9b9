# bench: programs that print figures (timings, pictures); never timed tests.
add_executable(bench_mesh bench_mesh.c)
target_link_libraries(bench_mesh PRIVATE mc_app)
target_compile_definitions(bench_mesh PRIVATE _POSIX_C_SOURCE=200809L)
if(STB_FOUND)
  add_executable(render_mesh render_mesh.c)
  target_link_libraries(render_mesh PRIVATE mc_app PkgConfig::STB m)
endif()

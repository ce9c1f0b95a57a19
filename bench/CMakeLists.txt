# Benchmarks: executables that print figures; not part of the test run.
add_executable(bench_single_body single_body_bench.cpp)
target_link_libraries(bench_single_body PRIVATE vibcon_models)
add_executable(bench_models models_bench.cpp)
target_link_libraries(bench_models PRIVATE vibcon_models)
if(TARGET vibcon_dem)
  add_executable(dem_bench dem_bench.cpp)
  target_link_libraries(dem_bench PRIVATE vibcon_dem)
endif()

# bench: programs that print performance figures; not part of the test run.
if(TARGET vibcon_dem)
  add_executable(dem_bench dem_bench.cpp)
  target_link_libraries(dem_bench PRIVATE vibcon_dem)
endif()

# dem: the embedded soft-sphere DEM of the finned trough.
add_library(vibcon_dem
  contact_law.cpp
  preparation.cpp
  pair_list.cpp
  particles.cpp
  settings.cpp
  system.cpp
  time_step.cpp
  walls.cpp)
target_link_libraries(vibcon_dem PUBLIC vibcon_core OpenMP::OpenMP_CXX)

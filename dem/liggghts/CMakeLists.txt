# dem/liggghts: the LIGGGHTS (MPI) engine: case folders, mpirun, reading results back.
add_library(vibcon_dem_liggghts case.cpp deck.cpp folder_run.cpp reader.cpp runner.cpp)
target_link_libraries(vibcon_dem_liggghts PUBLIC vibcon_dem)

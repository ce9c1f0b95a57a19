# optimize: NLopt search of fin geometry and drive over a reduced model.
add_library(vibcon_optimize
  design.cpp
  design_file.cpp
  search.cpp)
target_link_libraries(vibcon_optimize PUBLIC vibcon_models NLopt::nlopt
  PRIVATE OpenMP::OpenMP_CXX)

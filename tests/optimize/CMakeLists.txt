vibcon_add_test_suite(optimize_tests
  design_test.cpp
  search_test.cpp
  LIBS vibcon_optimize)

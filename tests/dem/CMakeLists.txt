vibcon_add_test_suite(dem_tests
  contact_test.cpp
  conservation_test.cpp
  incline_test.cpp
  run_test.cpp
  walls_test.cpp
  LIBS vibcon_dem)

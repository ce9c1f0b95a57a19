vibcon_add_test_suite(dem_tests
  contact_test.cpp
  contact_laws_test.cpp
  cohesion_test.cpp
  gas_drag_test.cpp
  checkpoint_test.cpp
  conservation_test.cpp
  heap_slice_test.cpp
  incline_test.cpp
  result_test.cpp
  run_test.cpp
  walls_test.cpp
  output_test.cpp
  LIBS vibcon_dem)
# The golden forces of the contact laws sit beside the tests.
target_compile_definitions(dem_tests PRIVATE DEM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The LIGGGHTS engine; its tests say "SKIPPED: LIGGGHTS not installed" where it is absent.
if(TARGET vibcon_dem_liggghts)
  add_executable(liggghts_tests liggghts_test.cpp)
  target_link_libraries(liggghts_tests PRIVATE vibcon_catch_main vibcon_dem_liggghts)
  catch_discover_tests(liggghts_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data"
               SKIP_REGULAR_EXPRESSION "SKIPPED: LIGGGHTS not installed")
endif()

# Counts every allocation of its process, so it is an executable of its own.
# Counting allocations needs the default allocator; AddressSanitizer brings its own.
if(NOT VIBCON_SANITIZE)
  vibcon_add_test_suite(dem_pair_list_allocation_tests pair_list_allocation_test.cpp LIBS vibcon_dem)
endif()

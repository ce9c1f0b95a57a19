vibcon_add_test_suite(models_tests
  contact_path_test.cpp
  cvode_integrator_test.cpp
  physical_bounds_test.cpp
  prediction_json_test.cpp
  registry_test.cpp
  single_body_test.cpp
  steady_state_test.cpp
  sweep_test.cpp
  LIBS vibcon_models)
# The trough modes, oblique and layered models: their own suite.
include(${CMAKE_CURRENT_SOURCE_DIR}/layered_oblique.cmake)

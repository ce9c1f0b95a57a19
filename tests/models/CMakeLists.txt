vibcon_add_test_suite(models_tests
  contact_path_test.cpp
  registry_test.cpp
  single_body_test.cpp
  sweep_test.cpp
  LIBS vibcon_models)

# The fuzz driver of the scenario reader and the models: 10,000 seeded inputs, capped in time.
add_executable(scenario_fuzz scenario_fuzz.cpp)
target_link_libraries(scenario_fuzz PRIVATE vibcon_calibrate)
add_test(NAME fuzz_scenario_reader_and_models_10000_inputs
  COMMAND scenario_fuzz --inputs 10000 --seed 1 --time-cap-s 400)
set_tests_properties(fuzz_scenario_reader_and_models_10000_inputs
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data" TIMEOUT 600)

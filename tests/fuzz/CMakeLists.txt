# The fuzz driver of the scenario reader and the models: 10,000 seeded inputs, capped in time.
add_executable(scenario_fuzz scenario_fuzz.cpp)
target_link_libraries(scenario_fuzz PRIVATE vibcon_calibrate CLI11::CLI11)
add_test(NAME fuzz_scenario_reader_and_models_10000_inputs
  COMMAND scenario_fuzz --inputs 10000 --seed 1 --time-cap-s 400)
set_tests_properties(fuzz_scenario_reader_and_models_10000_inputs
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data" TIMEOUT 600)

# The fuzz driver of the command line: 10,000 seeded argument lists, each run as vibcon in a
# forked child, two at a time, capped in time.
# The sanitizer build, several times slower per input, runs the first 2,000 of the same inputs.
add_executable(cli_fuzz cli_fuzz.cpp)
target_link_libraries(cli_fuzz PRIVATE vibcon_cli)
if(VIBCON_SANITIZE)
  set(cli_fuzz_inputs 2000)
else()
  set(cli_fuzz_inputs 10000)
endif()
add_test(NAME fuzz_command_line_${cli_fuzz_inputs}_inputs
  COMMAND cli_fuzz --inputs ${cli_fuzz_inputs} --seed 1 --jobs 2 --time-cap-s 500)
set_tests_properties(fuzz_command_line_${cli_fuzz_inputs}_inputs
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data" TIMEOUT 600 PROCESSORS 2)

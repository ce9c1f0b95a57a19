# cli: the one `vibcon` executable; thin, every command calls the libraries. The commands are
# a library of their own so that the CLI fuzz driver runs the same program in process.
add_library(vibcon_cli STATIC
  app.cpp
  cache_command.cpp
  calibrate_command.cpp
  campaign_command.cpp
  compare_command.cpp
  correct_command.cpp
  dem_command.cpp
  dem_snapshot_plot.cpp
  dem_liggghts.cpp
  facts_command.cpp
  model_options.cpp
  models_command.cpp
  option_names.cpp
  option_suggestion.cpp
  optimize_command.cpp
  predict_command.cpp
  report_command.cpp
  report_inputs.cpp
  report_page.cpp
  result_output.cpp
  gnuplot.cpp
  scenario_options.cpp
  sweep_command.cpp
  sweep_csv.cpp
  sweep_plot.cpp
  verify_command.cpp
)
target_link_libraries(vibcon_cli PUBLIC vibcon_models vibcon_optimize vibcon_dem_liggghts vibcon_calibrate
  CLI11::CLI11 OpenMP::OpenMP_CXX)
# The commands parse options, call the libraries and print: none of the numerical work is here,
# and -O1 halves their compile time (CLI11's header-only code is most of it), so a clean build
# of the command stays under 2 minutes on 2 cores. The libraries keep the build type's level.
target_compile_options(vibcon_cli PRIVATE -O1)
add_executable(vibcon main.cpp)
target_link_libraries(vibcon PRIVATE vibcon_cli)
install(TARGETS vibcon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

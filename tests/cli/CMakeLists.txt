# End-to-end checks of the executable: bad input, output files, install.
add_test(NAME cli_bad_input_exits_2_and_writes_nothing
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:vibcon>)
add_test(NAME cli_predict_and_sweep_outputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outputs.sh $<TARGET_FILE:vibcon>)
add_test(NAME cli_calibrate_bad_input_exits_2_and_writes_nothing
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_bad_input.sh $<TARGET_FILE:vibcon>)
set_tests_properties(cli_bad_input_exits_2_and_writes_nothing cli_predict_and_sweep_outputs
  cli_calibrate_bad_input_exits_2_and_writes_nothing
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
add_test(NAME cli_run_cache_check_and_rebuild_from_manifest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_cache.sh $<TARGET_FILE:vibcon>)
set_tests_properties(cli_run_cache_check_and_rebuild_from_manifest
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
add_test(NAME cli_install_finds_its_data
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${PROJECT_BINARY_DIR})
add_test(NAME cli_liggghts_engine_options_and_failures
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_cli.sh $<TARGET_FILE:vibcon>)
set_tests_properties(cli_liggghts_engine_options_and_failures
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
# Needs LIGGGHTS and mpirun; skipped (exit 77) where they are not installed.
add_test(NAME cli_liggghts_campaign_resumes_and_feeds_calibrate_and_verify
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_campaign.sh $<TARGET_FILE:vibcon>)
set_tests_properties(cli_liggghts_campaign_resumes_and_feeds_calibrate_and_verify
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data" SKIP_RETURN_CODE 77)
add_test(NAME cli_campaign_shards_merge_to_the_one_process_dataset
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_shards.sh $<TARGET_FILE:vibcon>)
set_tests_properties(cli_campaign_shards_merge_to_the_one_process_dataset
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
add_test(NAME cli_dem_killed_and_resumed_is_bit_identical
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dem_kill_resume.sh $<TARGET_FILE:vibcon>)
# Alone on the machine: its kills are timed against a reference run, which other tests
# running beside it would slow down unevenly.
set_tests_properties(cli_dem_killed_and_resumed_is_bit_identical
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data" RUN_SERIAL TRUE)
add_test(NAME cli_report_page_holds_the_prediction_and_refuses_bad_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report.sh $<TARGET_FILE:vibcon>)
# Needs chromium-headless-shell (scripts/test.sh installs it); skipped (exit 77) without it.
# The screenshot of the page is left in the build folder as the test's output.
add_test(NAME cli_report_opens_in_a_headless_browser_with_every_figure_drawn
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser.sh $<TARGET_FILE:vibcon>
          ${PROJECT_BINARY_DIR}/test-output/report-screenshot.png)
set_tests_properties(cli_report_page_holds_the_prediction_and_refuses_bad_input
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
set_tests_properties(cli_report_opens_in_a_headless_browser_with_every_figure_drawn
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data" SKIP_RETURN_CODE 77)
add_test(NAME cli_optimize_dem_check_splits_the_gain
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optimize_dem_check.sh $<TARGET_FILE:vibcon>)
set_tests_properties(cli_optimize_dem_check_splits_the_gain
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
add_test(NAME cli_optimize_on_the_moon_gives_the_earth_optimums_similar_image
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optimize_gravity_similarity.sh $<TARGET_FILE:vibcon>)
set_tests_properties(cli_optimize_on_the_moon_gives_the_earth_optimums_similar_image
  PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data")

# Tests of the trough modes, the oblique-vibration and the layered-slip models, as their own
# suite. Included once, from tests/CMakeLists.txt or tests/models/CMakeLists.txt.
include_guard(GLOBAL)
vibcon_add_test_suite(layered_oblique_tests
  ${CMAKE_CURRENT_LIST_DIR}/trough_modes_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/oblique_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/layered_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/layered_cohesion_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/film_flow_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gentle_throw_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/inelastic_flight_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fin_grip_test.cpp
  LIBS vibcon_models)

# Bad input at the command line: exit code 2 and no output file.
if(TARGET vibcon)
  foreach(bad "-m layered -p layers=-1" "-m layered -p chain_damping_ratio=0"
              "-m oblique -p first_damping_ratio=0" "-m oblique -p first_frequency_hz=0"
              "--mode-frequency-hz 0" "--mode-damping-ratio -0.1")
    string(MAKE_C_IDENTIFIER "${bad}" id)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/bad_${id}.csv)
    add_test(NAME "cli rejects ${bad}"
      COMMAND sh -c "rm -f '${out}'; '$<TARGET_FILE:vibcon>' predict ${bad} --trajectory '${out}'; rc=$?; test $rc -eq 2 && test ! -e '${out}'")
    set_tests_properties("cli rejects ${bad}" PROPERTIES
      ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
  endforeach()
endif()

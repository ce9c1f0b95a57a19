# Catch2 test suites, one executable per layer, every test case registered with CTest.
include(Catch)
add_library(vibcon_catch_main STATIC catch_main.cpp)
target_link_libraries(vibcon_catch_main PUBLIC Catch2::Catch2)

# vibcon_add_test_suite(<name> <sources>... LIBS <libs>...)
function(vibcon_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE vibcon_catch_main ${ARG_LIBS})
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES ENVIRONMENT "VIBCON_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endfunction()

foreach(layer core models dem calibrate optimize)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
if(TARGET vibcon AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# vibcon: design tool for vibratory conveyors of planetary regolith on finned troughs.
cmake_minimum_required(VERSION 3.20)
project(vibcon VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VIBCON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VIBCON_BUILD_TESTS "Build the Catch2 test suite" ON)

option(VIBCON_WERROR "Treat compiler warnings as errors (CI builds with it)" OFF)
# Most of a clean build's time is the same header-only libraries (CLI11, nlohmann-json, toml11,
# Eigen) parsed and their inline code generated again in every file; compiling each library's
# files a batch at a time does that once per batch (docs/building.md has the figures). Turn it
# off for quicker rebuilds of one edited file.
option(VIBCON_UNITY_BUILD "Compile each library's sources in batches (faster clean builds)" ON)

add_compile_options(-Wall -Wextra)
# GCC 12 reports -Wrestrict on std::string concatenation inside libstdc++'s own char_traits at
# -O2 and above (GCC bug 105329, fixed in 13): a false positive, silenced for those versions only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(VIBCON_WERROR)
  add_compile_options(-Werror)
endif()
if(VIBCON_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(toml11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

include(GNUInstallDirs)
# Where an installed vibcon looks for its shipped data (default scenario, calibrations).
set(VIBCON_INSTALL_DATADIR "${CMAKE_INSTALL_FULL_DATADIR}/vibcon")

# Version and commit baked into the binary; re-read at every build so --version never lies.
add_custom_target(vibcon_version_header
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUTPUT=${CMAKE_BINARY_DIR}/generated/vibcon_version.hpp
    -DVERSION=${PROJECT_VERSION}
    -DSOURCE_DATADIR=${CMAKE_SOURCE_DIR}/data
    -DINSTALL_DATADIR=${VIBCON_INSTALL_DATADIR}
    -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/vibcon_version.hpp)

# Static libraries link nothing, so one library's files need not wait for another's archive:
# both cores stay busy from the first file to the last.
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)
add_subdirectory(core)
add_subdirectory(models)
foreach(layer dem calibrate optimize)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
if(EXISTS ${CMAKE_SOURCE_DIR}/cli/predict_command.cpp)
  add_subdirectory(cli)
endif()
add_subdirectory(bench)

if(VIBCON_UNITY_BUILD)
  foreach(library vibcon_core vibcon_models vibcon_dem vibcon_dem_liggghts vibcon_calibrate vibcon_optimize vibcon_cli)
    if(TARGET ${library})
      set_target_properties(${library} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
    endif()
  endforeach()
endif()

if(VIBCON_BUILD_TESTS)
  find_package(Catch2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

# Datasets, manifests, calibrations and presets only: a run cache left in data/ is never shipped.
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vibcon PATTERN "dem-cache" EXCLUDE)

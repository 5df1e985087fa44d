cmake_minimum_required(VERSION 3.22)
project(proxnav VERSION 0.1.0 LANGUAGES CXX)

# proxnav: activity-aware social navigation. One static library per module (include/proxnav/<m>,
# src/<m>), each linking only the modules on lower floors (README "Architecture").

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The tool, tests and benchmarks are built only when proxnav is the top-level project (not when
# another project pulls it in with add_subdirectory, which then needs neither CLI11 nor spdlog);
# install rules are there in both cases.
option(PROXNAV_BUILD_CLI "Build the proxnav command-line tool (CLI11, spdlog)" ${PROJECT_IS_TOP_LEVEL})
option(PROXNAV_BUILD_TESTS "Build the GoogleTest suite (needs the tool)" ${PROJECT_IS_TOP_LEVEL})
option(PROXNAV_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(PROXNAV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PROXNAV_TSAN "Build with ThreadSanitizer (scripts/tsan.sh; not with PROXNAV_SANITIZE)" OFF)
option(PROXNAV_FUZZ "Build the libFuzzer targets test/fuzz/fuzz_*.cpp (clang only; scripts/fuzz.sh)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ompl 1.5 REQUIRED)
if(PROXNAV_BUILD_TESTS AND NOT PROXNAV_BUILD_CLI)
  message(FATAL_ERROR "PROXNAV_BUILD_TESTS=ON needs PROXNAV_BUILD_CLI=ON: the end-to-end tests run the tool")
endif()
if(PROXNAV_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  find_package(spdlog REQUIRED)
endif()
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(PUGIXML IMPORTED_TARGET pugixml)
if(NOT PUGIXML_FOUND)
  find_package(pugixml REQUIRED)
  add_library(PkgConfig::PUGIXML ALIAS pugixml::pugixml)
endif()

# OMPL exports variables only; wrap libompl alone so Boost's .so names are not needed at link time.
find_library(PROXNAV_OMPL_LIB NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
add_library(proxnav_ompl INTERFACE)
target_link_libraries(proxnav_ompl INTERFACE ${PROXNAV_OMPL_LIB})
target_include_directories(proxnav_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
if(TARGET yaml-cpp::yaml-cpp)
  set(PROXNAV_YAML yaml-cpp::yaml-cpp)
else()
  set(PROXNAV_YAML yaml-cpp)
endif()

add_library(proxnav_warnings INTERFACE)
target_compile_options(proxnav_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(PROXNAV_SANITIZE)
  target_compile_options(proxnav_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(proxnav_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(PROXNAV_TSAN)
  if(PROXNAV_SANITIZE)
    message(FATAL_ERROR "PROXNAV_TSAN and PROXNAV_SANITIZE cannot be combined")
  endif()
  target_compile_options(proxnav_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(proxnav_warnings INTERFACE -fsanitize=thread)
endif()
if(PROXNAV_FUZZ)
  # Coverage instrumentation for libFuzzer plus ASan/UBSan in every proxnav library and program.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PROXNAV_FUZZ=ON needs clang with libFuzzer (compiler here: "
            "${CMAKE_CXX_COMPILER_ID}). Use -DCMAKE_CXX_COMPILER=clang++ in a fresh build dir; "
            "Debian packages: clang libclang-rt-14-dev (scripts/fuzz.sh does all of this).")
  endif()
  target_compile_options(proxnav_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(proxnav_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(PROXNAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

include(GNUInstallDirs)
set(PROXNAV_INCLUDE_DIRS $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# proxnav_module(NAME DEPS...): library proxnav::NAME from src/NAME/*.cpp, tests from
# test/NAME/*.cpp.
function(proxnav_module name)
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(proxnav_${name} STATIC ${srcs})
    target_link_libraries(proxnav_${name} PUBLIC ${ARGN} PRIVATE proxnav_warnings)
    target_include_directories(proxnav_${name} PUBLIC ${PROXNAV_INCLUDE_DIRS})
    target_compile_features(proxnav_${name} PUBLIC cxx_std_20)  # the headers need it too
  else()
    add_library(proxnav_${name} INTERFACE)
    target_link_libraries(proxnav_${name} INTERFACE ${ARGN})
    target_include_directories(proxnav_${name} INTERFACE ${PROXNAV_INCLUDE_DIRS})
    target_compile_features(proxnav_${name} INTERFACE cxx_std_20)
  endif()
  set_target_properties(proxnav_${name} PROPERTIES EXPORT_NAME ${name})
  add_library(proxnav::${name} ALIAS proxnav_${name})
  set_property(GLOBAL APPEND PROPERTY PROXNAV_LIBRARIES proxnav_${name})
  if(PROXNAV_BUILD_TESTS)
    file(GLOB tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/${name}/*.cpp)
    if(tests)
      add_executable(test_${name} ${tests})
      target_link_libraries(test_${name} PRIVATE proxnav_${name} proxnav_testing GTest::gtest_main
                            proxnav_warnings)
      gtest_discover_tests(test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                           PROPERTIES LABELS "unit" TIMEOUT 600 DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endfunction()

if(PROXNAV_BUILD_TESTS)
  # Shared test helpers (tiny grids, ASCII printer, temp dirs), header-only.
  add_library(proxnav_testing INTERFACE)
  target_include_directories(proxnav_testing INTERFACE ${PROJECT_SOURCE_DIR}/test)
  target_link_libraries(proxnav_testing INTERFACE Eigen3::Eigen)
  target_compile_definitions(proxnav_testing INTERFACE
                             PROXNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Floors (SPEC §10): a module links only modules below it.
proxnav_module(common)
proxnav_module(geometry proxnav_common Eigen3::Eigen)
proxnav_module(costmap proxnav_geometry)
proxnav_module(pddl proxnav_common)
proxnav_module(proxemics proxnav_costmap)
proxnav_module(navigation proxnav_costmap proxnav_ompl)
proxnav_module(simulation proxnav_geometry)
proxnav_module(execution proxnav_pddl)
proxnav_module(actions proxnav_proxemics proxnav_navigation proxnav_execution)
proxnav_module(metrics proxnav_simulation proxnav_costmap)
proxnav_module(mission proxnav_actions proxnav_metrics proxnav_simulation)
proxnav_module(io proxnav_mission ${PROXNAV_YAML} PNG::PNG PkgConfig::CAIRO PkgConfig::PUGIXML
               nlohmann_json::nlohmann_json)

# The thin command-line front end. Each src/cli/cmd_*.cpp registers its subcommands itself.
if(PROXNAV_BUILD_CLI)
  file(GLOB cli_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
  add_executable(proxnav ${cli_srcs})
  target_link_libraries(proxnav PRIVATE proxnav_io CLI11::CLI11 spdlog::spdlog proxnav_warnings)
  target_compile_definitions(proxnav PRIVATE PROXNAV_VERSION="${PROJECT_VERSION}")
  install(TARGETS proxnav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Using proxnav from another CMake project (README "Using the library"): proxnav::proxnav links every
# module; proxnav::<module> links one floor and those below. The same names work after
# find_package(proxnav CONFIG) on an installed tree and after add_subdirectory(proxnav).
add_library(proxnav_all INTERFACE)
target_link_libraries(proxnav_all INTERFACE proxnav_io)
set_target_properties(proxnav_all PROPERTIES EXPORT_NAME proxnav)
add_library(proxnav::proxnav ALIAS proxnav_all)
set_target_properties(proxnav_warnings PROPERTIES EXPORT_NAME warnings)
set_target_properties(proxnav_ompl PROPERTIES EXPORT_NAME ompl)

include(CMakePackageConfigHelpers)
set(PROXNAV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/proxnav)
get_property(proxnav_libraries GLOBAL PROPERTY PROXNAV_LIBRARIES)
install(TARGETS ${proxnav_libraries} proxnav_all proxnav_warnings proxnav_ompl EXPORT proxnavTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/proxnav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY domains scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/proxnav)
install(EXPORT proxnavTargets NAMESPACE proxnav:: DESTINATION ${PROXNAV_CMAKE_DIR})
configure_package_config_file(cmake/proxnavConfig.cmake.in ${PROJECT_BINARY_DIR}/proxnavConfig.cmake
                              INSTALL_DESTINATION ${PROXNAV_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/proxnavConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/proxnavConfig.cmake ${PROJECT_BINARY_DIR}/proxnavConfigVersion.cmake
        DESTINATION ${PROXNAV_CMAKE_DIR})
if(NOT PROJECT_IS_TOP_LEVEL)
  set(proxnav_DATA_DIR ${PROJECT_SOURCE_DIR} PARENT_SCOPE)  # domains/ and scenarios/
endif()

if(PROXNAV_BUILD_TESTS)
  # End-to-end tests of the proxnav executable (test/cli/*.cpp), run against the built binary.
  file(GLOB cli_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/cli/*.cpp)
  if(cli_tests)
    add_executable(test_cli ${cli_tests})
    target_link_libraries(test_cli PRIVATE proxnav_io proxnav_testing GTest::gtest_main proxnav_warnings)
    target_compile_definitions(test_cli PRIVATE PROXNAV_EXE="$<TARGET_FILE:proxnav>")
    add_dependencies(test_cli proxnav)
    gtest_discover_tests(test_cli WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         PROPERTIES LABELS "cli" TIMEOUT 600 DISCOVERY_TIMEOUT 60)
  endif()
endif()

if(PROXNAV_BUILD_TESTS AND NOT (PROXNAV_SANITIZE OR PROXNAV_TSAN OR PROXNAV_FUZZ))
  # A user's project built against this build's `cmake --install` (find_package) and configured
  # with add_subdirectory (test/consumer).
  add_test(NAME consumer_find_package
           COMMAND bash ${PROJECT_SOURCE_DIR}/test/consumer/check.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_BINARY_DIR}/consumer)
  set_tests_properties(consumer_find_package PROPERTIES LABELS "consumer" TIMEOUT 600)
endif()

if(PROXNAV_BUILD_TESTS)
  # Randomised safety properties over whole missions (test/property/*.cpp). The same binary runs a
  # reduced sample in the default suite and the full sample under the "slow" label.
  file(GLOB property_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/property/*.cpp)
  if(property_tests)
    add_executable(test_property ${property_tests})
    target_link_libraries(test_property PRIVATE proxnav_io proxnav_testing GTest::gtest_main proxnav_warnings)
    add_test(NAME property_safety_reduced COMMAND test_property)
    set_tests_properties(property_safety_reduced PROPERTIES LABELS "property"
                         ENVIRONMENT "PROXNAV_PROPERTY_RUNS=100" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    add_test(NAME property_safety_full COMMAND test_property)
    set_tests_properties(property_safety_full PROPERTIES LABELS "property;slow"
                         ENVIRONMENT "PROXNAV_PROPERTY_RUNS=1000" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
endif()

if(PROXNAV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bench_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  foreach(b ${bench_srcs})
    get_filename_component(bname ${b} NAME_WE)
    add_executable(${bname} ${b})
    target_link_libraries(${bname} PRIVATE proxnav_io benchmark::benchmark_main proxnav_warnings)
    target_compile_definitions(${bname} PRIVATE PROXNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

if(PROXNAV_FUZZ)
  # One libFuzzer program per test/fuzz/fuzz_<name>.cpp (libFuzzer provides main).
  file(GLOB fuzz_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/fuzz/fuzz_*.cpp)
  foreach(f ${fuzz_srcs})
    get_filename_component(fname ${f} NAME_WE)
    add_executable(${fname} ${f})
    target_link_libraries(${fname} PRIVATE proxnav_io proxnav_warnings)
    target_link_options(${fname} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${fname} PRIVATE PROXNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

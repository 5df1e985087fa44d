# A project of a proxnav user: it unit-tests goal selection on the bundled house map. It finds an
# installed proxnav with find_package, or with -DPROXNAV_SOURCE=DIR takes a source tree with
# add_subdirectory. test/consumer/check.sh builds the first against `cmake --install` and
# configures the second.
cmake_minimum_required(VERSION 3.22)
project(proxnav_consumer LANGUAGES CXX)

# No CMAKE_CXX_STANDARD here: proxnav's targets require C++20 of whoever links them.
if(PROXNAV_SOURCE)
  add_subdirectory(${PROXNAV_SOURCE} proxnav)
else()
  find_package(proxnav 0.1 REQUIRED CONFIG)
endif()
find_package(GTest REQUIRED)

add_executable(goal_selection_test goal_selection_test.cpp)
target_link_libraries(goal_selection_test PRIVATE proxnav::proxnav GTest::gtest_main)
target_compile_options(goal_selection_test PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_compile_definitions(goal_selection_test PRIVATE PROXNAV_DATA="${proxnav_DATA_DIR}")

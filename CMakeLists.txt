cmake_minimum_required(VERSION 3.18)
project(crushbox VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# make test-sanitize: AddressSanitizer + UndefinedBehaviorSanitizer over crushbox and its tests (ctest -LE sanitizer_skip);
# make fuzz: libFuzzer targets (clang) of tests/fuzz/, the library instrumented for coverage
option(CRUSHBOX_SANITIZE "build with -fsanitize=address,undefined (stop at the first report)" OFF)
option(CRUSHBOX_FUZZ "build the libFuzzer targets of tests/fuzz/ only (needs clang)" OFF)
option(CRUSHBOX_BENCHMARKS "build the benchmarks of bench/ (make bench); the tests do not need them" OFF)
if(CRUSHBOX_SANITIZE OR CRUSHBOX_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(CRUSHBOX_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Debian ships CMake configs for all four
find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(doctest REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(OpenMP REQUIRED)   # the soft method's threads (gcc's libgomp)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# One static library per layer (docs/code-layout.md), each linking only the layers below it, so a
# call upward does not link; tests/check_layers.cmake checks every #include against the same order.
# Headers are named by path from src/ or third_party_adapters/ ("physics/engine.hpp", "box2d/...").
# Box2D, yaml-cpp and cairo are private to their adapters: no other target sees their headers.
#   model  <-  files, physics  <-  input, box2d adapter (physics), cairo adapter (files)
#          <-  yaml adapter (input)  <-  run  <-  sweep  <-  the program
function(crushbox_layer name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/third_party_adapters)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_libraries(${name} ${ARGN})
endfunction()
crushbox_layer(crushbox_model src/model PUBLIC Eigen3::Eigen)
target_compile_definitions(crushbox_model PUBLIC CRUSHBOX_VERSION="${PROJECT_VERSION}")
crushbox_layer(crushbox_files src/files PUBLIC crushbox_model)
crushbox_layer(crushbox_physics src/physics PUBLIC crushbox_model OpenMP::OpenMP_CXX)
crushbox_layer(crushbox_input src/input PUBLIC crushbox_files)
crushbox_layer(crushbox_box2d third_party_adapters/box2d PUBLIC crushbox_physics PRIVATE box2d::box2d)
crushbox_layer(crushbox_cairo third_party_adapters/cairo PUBLIC crushbox_files PRIVATE PkgConfig::CAIRO)
crushbox_layer(crushbox_yaml third_party_adapters/yaml PUBLIC crushbox_input PRIVATE yaml-cpp)
crushbox_layer(crushbox_run src/run PUBLIC crushbox_input crushbox_box2d crushbox_cairo)
crushbox_layer(crushbox_sweep src/sweep PUBLIC crushbox_run crushbox_yaml)

if(CRUSHBOX_FUZZ)
  # one executable per tests/fuzz/fuzz_*.cpp; nothing else is built
  file(GLOB FUZZ_TARGETS CONFIGURE_DEPENDS tests/fuzz/fuzz_*.cpp)
  foreach(target ${FUZZ_TARGETS})
    get_filename_component(name ${target} NAME_WE)
    add_executable(${name} ${target})
    target_link_libraries(${name} PRIVATE crushbox_sweep)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
  return()
endif()

add_executable(crushbox src/main.cpp)
target_link_libraries(crushbox PRIVATE crushbox_sweep)
target_compile_options(crushbox PRIVATE -Wall -Wextra)

# tests: doctest unit tests (one file per source file), and scenario tests through the real binary
enable_testing()
include(doctest)
file(GLOB UNIT_TESTS CONFIGURE_DEPENDS tests/unit/*.cpp)
add_executable(crushbox_tests ${UNIT_TESTS})
target_link_libraries(crushbox_tests PRIVATE crushbox_sweep doctest::doctest box2d::box2d)
target_compile_options(crushbox_tests PRIVATE -Wall -Wextra)
# every ctest entry must run exactly one doctest case: a name that CMake splits (a ';') or that
# doctest's filter reads otherwise would run none and pass; doctest's summary line tells. A test that
# cannot set up its condition prints CRUSHBOX-SKIP and ctest reports it skipped, not passed.
# OpenMP's idle threads sleep instead of spinning: two tests share the two cores of a small machine.
set(ONE_CASE_PROPERTIES
  FAIL_REGULAR_EXPRESSION "test cases: +([02-9]|[1-9][0-9]+) [|]"
  SKIP_REGULAR_EXPRESSION "CRUSHBOX-SKIP"
  ENVIRONMENT "OMP_WAIT_POLICY=passive")
doctest_discover_tests(crushbox_tests PROPERTIES ${ONE_CASE_PROPERTIES})

file(GLOB SCENARIO_TESTS CONFIGURE_DEPENDS tests/scenario/*.cpp)
add_executable(crushbox_scenario_tests ${SCENARIO_TESTS})
target_link_libraries(crushbox_scenario_tests PRIVATE crushbox_sweep doctest::doctest)
target_compile_definitions(crushbox_scenario_tests PRIVATE
  CRUSHBOX_BIN="$<TARGET_FILE:crushbox>"
  CRUSHBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CRUSHBOX_TEST_DIR="${CMAKE_BINARY_DIR}/test_runs")
add_dependencies(crushbox_scenario_tests crushbox)
doctest_discover_tests(crushbox_scenario_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} PROPERTIES ${ONE_CASE_PROPERTIES})
# the layers' order on every #include (tests/check_layers.cmake); a test name with spaces
if(POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW)
endif()
add_test(NAME "layers: each include names its own layer or a lower one and third-party headers stay in their adapters"
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/tests/check_layers.cmake)
set_tests_properties("layers: each include names its own layer or a lower one and third-party headers stay in their adapters"
                     PROPERTIES LABELS unit)
# labels: ctest -L unit, -L scenario, -L slow, -L sanitizer_skip (tests/test_labels.cmake, read by ctest
# after the discovered tests)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_SOURCE_DIR}/tests/test_labels.cmake)

# benchmarks print numbers; they are not tests
if(CRUSHBOX_BENCHMARKS)
  file(GLOB BENCHES CONFIGURE_DEPENDS bench/*.cpp)
  foreach(bench ${BENCHES})
    get_filename_component(name ${bench} NAME_WE)
    add_executable(${name} ${bench})
    target_link_libraries(${name} PRIVATE crushbox_sweep box2d::box2d)
  endforeach()
endif()

cmake_minimum_required(VERSION 3.18)
project(crushbox VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# make test-sanitize: AddressSanitizer + UndefinedBehaviorSanitizer over crushbox and its tests;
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

# the model (src/) and the adapters to Box2D and yaml-cpp, one library
# src/ is grouped by concept (model, physics, run, files, input), third_party_adapters/ by library;
# every folder is on the include path, so a header is named by its file name alone
set(SOURCE_FOLDERS src/model src/physics src/run src/files src/input src/sweep
    third_party_adapters/box2d third_party_adapters/yaml third_party_adapters/cairo)
set(MODEL_SOURCES)
foreach(folder ${SOURCE_FOLDERS})
  file(GLOB folder_sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  list(APPEND MODEL_SOURCES ${folder_sources})
endforeach()
# headers are found by file name alone, so two folders must never hold the same name
set(seen_names)
foreach(folder ${SOURCE_FOLDERS})
  file(GLOB folder_files CONFIGURE_DEPENDS ${folder}/*.hpp ${folder}/*.cpp)
  foreach(f ${folder_files})
    get_filename_component(name ${f} NAME)
    if(name IN_LIST seen_names)
      message(FATAL_ERROR "${name} exists in two source folders (${f}): give one of them another name")
    endif()
    list(APPEND seen_names ${name})
  endforeach()
endforeach()
add_library(crushbox_model STATIC ${MODEL_SOURCES})
target_include_directories(crushbox_model PUBLIC ${SOURCE_FOLDERS})
target_link_libraries(crushbox_model PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE box2d::box2d yaml-cpp PkgConfig::CAIRO)
target_compile_options(crushbox_model PRIVATE -Wall -Wextra)
target_compile_definitions(crushbox_model PUBLIC CRUSHBOX_VERSION="${PROJECT_VERSION}")

if(CRUSHBOX_FUZZ)
  # one executable per tests/fuzz/fuzz_*.cpp; nothing else is built
  file(GLOB FUZZ_TARGETS CONFIGURE_DEPENDS tests/fuzz/fuzz_*.cpp)
  foreach(target ${FUZZ_TARGETS})
    get_filename_component(name ${target} NAME_WE)
    add_executable(${name} ${target})
    target_link_libraries(${name} PRIVATE crushbox_model)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
  return()
endif()

add_executable(crushbox src/main.cpp)
target_link_libraries(crushbox PRIVATE crushbox_model)
target_compile_options(crushbox PRIVATE -Wall -Wextra)

# tests: doctest unit tests (one file per source file), and scenario tests through the real binary
enable_testing()
include(doctest)
file(GLOB UNIT_TESTS CONFIGURE_DEPENDS tests/unit/*.cpp)
add_executable(crushbox_tests ${UNIT_TESTS})
target_link_libraries(crushbox_tests PRIVATE crushbox_model doctest::doctest box2d::box2d)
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
target_link_libraries(crushbox_scenario_tests PRIVATE crushbox_model doctest::doctest)
target_compile_definitions(crushbox_scenario_tests PRIVATE
  CRUSHBOX_BIN="$<TARGET_FILE:crushbox>"
  CRUSHBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(crushbox_scenario_tests crushbox)
doctest_discover_tests(crushbox_scenario_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} PROPERTIES ${ONE_CASE_PROPERTIES})
# labels: ctest -L unit, -L scenario, -L slow (tests/test_labels.cmake, read by ctest after the
# discovered tests)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_SOURCE_DIR}/tests/test_labels.cmake)

# benchmarks print numbers; they are not tests
if(CRUSHBOX_BENCHMARKS)
  file(GLOB BENCHES CONFIGURE_DEPENDS bench/*.cpp)
  foreach(bench ${BENCHES})
    get_filename_component(name ${bench} NAME_WE)
    add_executable(${name} ${bench})
    target_link_libraries(${name} PRIVATE crushbox_model box2d::box2d)
  endforeach()
endif()

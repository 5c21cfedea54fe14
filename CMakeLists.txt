cmake_minimum_required(VERSION 3.25)
project(debrisbox VERSION 0.6.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEBRISBOX_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(DEBRISBOX_WERROR "Treat compiler warnings as errors (CI turns it on)" OFF)
# The test suite is built when GoogleTest is installed (README, command 2); AUTO skips it quietly otherwise,
# so that the program builds with the runtime packages alone (command 1). ON requires it, OFF never builds it.
set(DEBRISBOX_TESTS AUTO CACHE STRING "Build the test suite: AUTO (when GoogleTest is found), ON or OFF")
set_property(CACHE DEBRISBOX_TESTS PROPERTY STRINGS AUTO ON OFF)
# The test families to build (each one executable, one CTest label; see below). CI's sanitizer stage builds
# only the ones it runs.
set(DEBRISBOX_TEST_FAMILIES "unit;physics;hard;scenes;paper;verify;demos;lammps" CACHE STRING
    "The test families to build (a ;-list of tests/ folders)")

# Every dependency comes from Debian 12 packages (README), and each target links exactly what its code
# includes. Eigen (header-only) is included by one file, src/common/least_squares.cpp, the least-squares
# engine; its header does not expose Eigen, so only debrisbox_base links it, privately.
find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)

set(DEBRISBOX_WARNINGS -Wall -Wextra)
if(DEBRISBOX_WERROR)
  list(APPEND DEBRISBOX_WARNINGS -Werror)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation at -O2 (GCC bug 105329), and,
  # once <string> comes from a precompiled header (which loses its system-header status for these middle-end
  # warnings), false -Wstringop-overflow, -Wstringop-overread and -Warray-bounds positives in the same inlined
  # memcpy (bug 105651). Real out-of-bounds accesses are the sanitizer stage's to catch.
  list(APPEND DEBRISBOX_WARNINGS -Wno-restrict -Wno-stringop-overflow -Wno-stringop-overread -Wno-array-bounds)
endif()
# DEBRISBOX_CODE_FLAGS: the program's own code (the libraries and the executable); the tests take the warnings only.
set(DEBRISBOX_CODE_FLAGS ${DEBRISBOX_WARNINGS})
if(DEBRISBOX_SANITIZE)
  # The program's code is instrumented, the tests' own is not: instrumenting gtest's and the assertions' code too
  # made CI's sanitizer build 14 minutes instead of 8.5, for nothing the sanitizers are there to find. What the CLI
  # tests run (the executable, which links no test code) is instrumented throughout; a unit test calls the
  # instrumented libraries, though an inline function of a header that the test file instantiates too may be
  # linked from the test's uninstrumented copy. -O1 as AddressSanitizer recommends, and line tables only (-g1) for
  # the stack traces: 2.6 times faster to compile than -O2 -g (measured on the largest files).
  list(APPEND DEBRISBOX_CODE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
       -fno-sanitize-recover=undefined -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(src/version.h.in ${CMAKE_BINARY_DIR}/generated/version.h @ONLY)

# The layers, each a library that links only the ones below it (docs/design.md draws them; the test
# Layers.IncludesRunDownward, tests/tools/check_layers.py, refuses an include that runs back up):
#   debrisbox_base    src/common, src/io (and io/states), src/process: small shared things, files, child processes
#   debrisbox_render  render/: off-screen frames (OSMesa), PNG (libpng), text (FreeType), the ffmpeg pipe
#   debrisbox_plots   src/plots: the paper's figures of a finished run, by gnuplot
#   debrisbox_core    src/scene, model, world (Box2D), sim, analysis, observers (and observers/lessons), interop
#   debrisbox_app     src/app/*: one folder per command, on the core, the renderer and the plots, and the
#                     command table (src/app/command_line.h, CLI11) that declares and runs them
#   debrisbox         src/main.cpp: declares the table, parses, runs the command
# Each library takes every .cpp under its folders (recursive globs), so that a new file needs no edit here.
function(debrisbox_sources out)
  set(sources)
  foreach(dir ${ARGN})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

debrisbox_sources(DEBRISBOX_BASE_SOURCES src/common src/io src/process)
add_library(debrisbox_base STATIC ${DEBRISBOX_BASE_SOURCES})
target_include_directories(debrisbox_base PUBLIC src ${CMAKE_BINARY_DIR}/generated)
target_compile_options(debrisbox_base PRIVATE ${DEBRISBOX_CODE_FLAGS})
target_link_libraries(debrisbox_base PRIVATE Eigen3::Eigen)

debrisbox_sources(DEBRISBOX_RENDER_SOURCES render)
add_library(debrisbox_render STATIC ${DEBRISBOX_RENDER_SOURCES})
# The source root, for "render/frame_worker.h".
target_include_directories(debrisbox_render PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(debrisbox_render PRIVATE ${DEBRISBOX_CODE_FLAGS})
target_link_libraries(debrisbox_render PUBLIC debrisbox_base PkgConfig::OSMESA PNG::PNG Freetype::Freetype
                      Threads::Threads)

debrisbox_sources(DEBRISBOX_PLOTS_SOURCES src/plots)
add_library(debrisbox_plots STATIC ${DEBRISBOX_PLOTS_SOURCES})
target_compile_options(debrisbox_plots PRIVATE ${DEBRISBOX_CODE_FLAGS})
target_link_libraries(debrisbox_plots PUBLIC debrisbox_base nlohmann_json::nlohmann_json Threads::Threads)

debrisbox_sources(DEBRISBOX_CORE_SOURCES src/scene src/model src/world src/sim src/analysis src/observers src/interop)
add_library(debrisbox_core STATIC ${DEBRISBOX_CORE_SOURCES})
target_compile_options(debrisbox_core PRIVATE ${DEBRISBOX_CODE_FLAGS})
target_link_libraries(debrisbox_core PUBLIC debrisbox_base box2d::box2d nlohmann_json::nlohmann_json)

debrisbox_sources(DEBRISBOX_APP_SOURCES src/app)
add_library(debrisbox_app STATIC ${DEBRISBOX_APP_SOURCES})
target_compile_options(debrisbox_app PRIVATE ${DEBRISBOX_CODE_FLAGS})
target_link_libraries(debrisbox_app PUBLIC debrisbox_core debrisbox_render debrisbox_plots CLI11::CLI11)

# Precompiled headers: the heavy headers most files include (nlohmann-json above all), parsed once per target
# instead of once per file (the program builds in about three quarters of the time).
set(DEBRISBOX_PCH <nlohmann/json.hpp> <string> <vector> <filesystem> <optional> <map> <memory> <functional>)
foreach(library debrisbox_core debrisbox_plots debrisbox_app)
  target_precompile_headers(${library} PRIVATE ${DEBRISBOX_PCH})
endforeach()

add_executable(debrisbox src/main.cpp)
target_compile_options(debrisbox PRIVATE ${DEBRISBOX_CODE_FLAGS})
target_link_libraries(debrisbox PRIVATE debrisbox_app CLI11::CLI11)

if(DEBRISBOX_TESTS STREQUAL "AUTO")
  find_package(GTest QUIET)
  if(GTest_FOUND)
    set(DEBRISBOX_BUILD_TESTS ON)
  else()
    message(STATUS "GoogleTest not found: the tests are not built (README, command 2 installs what they need)")
  endif()
elseif(DEBRISBOX_TESTS)
  find_package(GTest REQUIRED)
  set(DEBRISBOX_BUILD_TESTS ON)
endif()

if(DEBRISBOX_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  # One executable per test family, so that CTest labels can select them, each linking what it tests:
  #   unit    - pure functions and modules, seconds (every layer: debrisbox_app)
  #   physics - verification against analytic values (the core only)
  #   hard    - numerical stability on hard cases: each survives within a stated error or is stopped (the core)
  #   scenes  - the program as a user runs it (CLI, scene files, outputs; the core reads its checkpoints)
  #   paper   - the paper's scenes at full size and its conclusions (about a minute)
  #   verify  - the analytic cases of `debrisbox verify` against their closed forms across dt/dt_c (debrisbox_app)
  #   demos   - each teaching demo's lesson number, from the demo run as a teacher runs it (under two minutes)
  #   lammps  - exported scenes run by LAMMPS (`lmp`) against debrisbox on the same scene (tests/lammps)
  set(DEBRISBOX_TEST_LINK_unit debrisbox_app)
  set(DEBRISBOX_TEST_LINK_physics debrisbox_core)
  set(DEBRISBOX_TEST_LINK_hard debrisbox_core)
  set(DEBRISBOX_TEST_LINK_scenes debrisbox_core)
  set(DEBRISBOX_TEST_LINK_paper debrisbox_core)
  set(DEBRISBOX_TEST_LINK_verify debrisbox_app)
  set(DEBRISBOX_TEST_LINK_demos debrisbox_core)
  set(DEBRISBOX_TEST_LINK_lammps debrisbox_core)
  foreach(family ${DEBRISBOX_TEST_FAMILIES})
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS tests/${family}/*.cpp)
    if(sources)
      add_executable(${family}_tests ${sources})
      target_compile_options(${family}_tests PRIVATE ${DEBRISBOX_WARNINGS})
      # Test helpers by their path from tests/: "unit/support/temp_dir.h", "scenes/cli_fixture.h".
      target_include_directories(${family}_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
      target_link_libraries(${family}_tests PRIVATE ${DEBRISBOX_TEST_LINK_${family}} GTest::gtest_main)
      target_precompile_headers(${family}_tests PRIVATE <gtest/gtest.h> ${DEBRISBOX_PCH})
      # The tests' own code at -O1 (the code they test keeps its build type's flags): most of a test file's
      # compile time is optimising what gtest and nlohmann-json instantiate, which no test needs fast.
      target_compile_options(${family}_tests PRIVATE -O1 $<$<BOOL:${DEBRISBOX_SANITIZE}>:-g1>)
      target_compile_definitions(${family}_tests PRIVATE
        DEBRISBOX_EXE="$<TARGET_FILE:debrisbox>"
        DEBRISBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
      add_dependencies(${family}_tests debrisbox)
      if(family STREQUAL "paper")
        # One process: the paper scenes run once and every conclusion reads their outputs.
        add_test(NAME paper_conclusions COMMAND paper_tests)
        set_tests_properties(paper_conclusions PROPERTIES LABELS paper TIMEOUT 1800)
      else()
        gtest_discover_tests(${family}_tests PROPERTIES LABELS ${family} DISCOVERY_TIMEOUT 60)
      endif()
    endif()
  endforeach()
  # Checks of the tree itself (Python 3, README command 2): the includes run down the layers, and every
  # relative link and image of the documentation leads to a file that exists.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND AND "unit" IN_LIST DEBRISBOX_TEST_FAMILIES)
    add_test(NAME Layers.IncludesRunDownward
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/tools/check_layers.py ${CMAKE_SOURCE_DIR})
    add_test(NAME Docs.EveryRelativeLinkResolves
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/tools/check_links.py ${CMAKE_SOURCE_DIR})
    set_tests_properties(Layers.IncludesRunDownward Docs.EveryRelativeLinkResolves PROPERTIES LABELS unit)
  endif()
endif()

include(cmake/fuzz.cmake)

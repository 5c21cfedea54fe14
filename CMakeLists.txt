cmake_minimum_required(VERSION 3.25)
project(debrisbox VERSION 0.5.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEBRISBOX_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(DEBRISBOX_TESTS "Build the test suite" ON)

# Every dependency comes from Debian 12 packages (see README), and each target links exactly what its code
# includes. Eigen (header-only) is included by one file, src/common/least_squares.cpp, the least-squares
# engine; its header does not expose Eigen, so only debrisbox_core links it, privately.
find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)

set(DEBRISBOX_WARNINGS -Wall -Wextra -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation at -O2 (GCC bug 105329).
  list(APPEND DEBRISBOX_WARNINGS -Wno-restrict)
endif()
if(DEBRISBOX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(src/version.h.in ${CMAKE_BINARY_DIR}/generated/version.h @ONLY)

# The layers, each a library that links only the ones below it:
#   debrisbox_files   crash-safe file writing (io/atomic_file), shared by the renderer and the core
#   debrisbox_core    the simulation and what it needs: common, scene, model, world (Box2D), sim, io, analysis
#   debrisbox_render  off-screen frames, PNG, the ffmpeg pipe (render/: OSMesa, libpng, FreeType)
#   debrisbox_app     commands and the run: app/ and plots/, on the core and the renderer
#   debrisbox         main.cpp: CLI11 fills the options, one call runs the command
add_library(debrisbox_files STATIC src/io/atomic_file.cpp)
target_include_directories(debrisbox_files PUBLIC src)
target_compile_options(debrisbox_files PRIVATE ${DEBRISBOX_WARNINGS})

set(DEBRISBOX_CORE_DIRS common scene model world sim io analysis lesson interop)
set(DEBRISBOX_CORE_SOURCES)
foreach(dir ${DEBRISBOX_CORE_DIRS})
  file(GLOB sources CONFIGURE_DEPENDS src/${dir}/*.cpp)
  list(APPEND DEBRISBOX_CORE_SOURCES ${sources})
endforeach()
list(REMOVE_ITEM DEBRISBOX_CORE_SOURCES ${CMAKE_SOURCE_DIR}/src/io/atomic_file.cpp)
add_library(debrisbox_core STATIC ${DEBRISBOX_CORE_SOURCES})
target_include_directories(debrisbox_core PUBLIC src ${CMAKE_BINARY_DIR}/generated)
target_compile_options(debrisbox_core PRIVATE ${DEBRISBOX_WARNINGS})
target_link_libraries(debrisbox_core PUBLIC debrisbox_files box2d::box2d nlohmann_json::nlohmann_json)
target_link_libraries(debrisbox_core PRIVATE Eigen3::Eigen)

file(GLOB DEBRISBOX_RENDER_SOURCES CONFIGURE_DEPENDS render/*.cpp)
add_library(debrisbox_render STATIC ${DEBRISBOX_RENDER_SOURCES})
# `render` for "frame_worker.h"; the source root too, for "render/frame_worker.h" from src/.
target_include_directories(debrisbox_render PUBLIC render src ${CMAKE_SOURCE_DIR})
target_compile_options(debrisbox_render PRIVATE ${DEBRISBOX_WARNINGS})
target_link_libraries(debrisbox_render PUBLIC debrisbox_files PkgConfig::OSMESA PNG::PNG Freetype::Freetype
                      Threads::Threads)

file(GLOB DEBRISBOX_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp src/plots/*.cpp src/verify/*.cpp)
add_library(debrisbox_app STATIC ${DEBRISBOX_APP_SOURCES})
target_compile_options(debrisbox_app PRIVATE ${DEBRISBOX_WARNINGS})
target_link_libraries(debrisbox_app PUBLIC debrisbox_core debrisbox_render)

add_executable(debrisbox src/main.cpp)
target_compile_options(debrisbox PRIVATE ${DEBRISBOX_WARNINGS})
target_link_libraries(debrisbox PRIVATE debrisbox_app CLI11::CLI11)

if(DEBRISBOX_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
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
  foreach(family unit physics hard scenes paper verify demos lammps)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS tests/${family}/*.cpp)
    if(sources)
      add_executable(${family}_tests ${sources})
      target_compile_options(${family}_tests PRIVATE ${DEBRISBOX_WARNINGS})
      target_link_libraries(${family}_tests PRIVATE ${DEBRISBOX_TEST_LINK_${family}} GTest::gtest_main)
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
endif()

include(cmake/fuzz.cmake)

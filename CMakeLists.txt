cmake_minimum_required(VERSION 3.25)
project(debrisbox VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEBRISBOX_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(DEBRISBOX_TESTS "Build the test suite" ON)

# Every dependency comes from Debian 12 packages (see README).
find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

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

# Crash-safe file writing, on its own so that the renderer (which does not depend on the core) uses it too.
add_library(debrisbox_files STATIC src/io/atomic_file.cpp)
target_include_directories(debrisbox_files PUBLIC src)
target_compile_options(debrisbox_files PRIVATE ${DEBRISBOX_WARNINGS})

file(GLOB_RECURSE DEBRISBOX_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(REMOVE_ITEM DEBRISBOX_CORE_SOURCES ${CMAKE_SOURCE_DIR}/src/main.cpp ${CMAKE_SOURCE_DIR}/src/io/atomic_file.cpp)
add_library(debrisbox_core STATIC ${DEBRISBOX_CORE_SOURCES})
target_include_directories(debrisbox_core PUBLIC src ${CMAKE_BINARY_DIR}/generated)
target_compile_options(debrisbox_core PRIVATE ${DEBRISBOX_WARNINGS})
target_link_libraries(debrisbox_core PUBLIC debrisbox_files box2d::box2d Eigen3::Eigen CLI11::CLI11
                      nlohmann_json::nlohmann_json)

add_executable(debrisbox src/main.cpp)
target_compile_options(debrisbox PRIVATE ${DEBRISBOX_WARNINGS})
target_link_libraries(debrisbox PRIVATE debrisbox_core)

if(DEBRISBOX_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One executable per test family, so that CTest labels can select them:
  #   unit    - pure functions and modules, seconds
  #   physics - verification against analytic values, under a few minutes
  #   scenes  - the program as a user runs it (CLI, scene files, outputs)
  #   paper   - the paper's scenes at full size and its conclusions (about a minute)
  foreach(family unit physics scenes paper)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS tests/${family}/*.cpp)
    if(sources)
      add_executable(${family}_tests ${sources})
      target_compile_options(${family}_tests PRIVATE ${DEBRISBOX_WARNINGS})
      target_link_libraries(${family}_tests PRIVATE debrisbox_core GTest::gtest_main)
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

# --- renderer (render/) ---
# Off-screen frames (OSMesa: no display, no EGL, no GPU), text through FreeType, PNG through libpng and
# MP4 through Debian's ffmpeg (run as a child process, not linked). debrisbox_core links it publicly so that
# the program and every test executable get it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)
file(GLOB DEBRISBOX_RENDER_SOURCES CONFIGURE_DEPENDS render/*.cpp)
add_library(debrisbox_render STATIC ${DEBRISBOX_RENDER_SOURCES})
# `render` for "frame_worker.h"; the source root too, for "render/frame_worker.h" from src/.
target_include_directories(debrisbox_render PUBLIC render src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(debrisbox_render PRIVATE ${DEBRISBOX_WARNINGS})
target_link_libraries(debrisbox_render PUBLIC debrisbox_files PkgConfig::OSMESA PNG::PNG Freetype::Freetype
                      Threads::Threads)
target_link_libraries(debrisbox_core PUBLIC debrisbox_render)
# --- end renderer (render/) ---
include(cmake/fuzz.cmake)

# libFuzzer harnesses for the four readers of untrusted input, tests/fuzz/*.cpp: the scene loader with --set
# overrides, the checkpoint decoder, the snapshots.bin reader and the state files of particles.from_file. Seeds: tests/fuzz/make_corpus.sh; runs, limits
# and regression inputs: tests/fuzz/run.sh.
#
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEBRISBOX_FUZZ=ON
#   cmake --build build-fuzz --target fuzz -j2
#   tests/fuzz/run.sh 30 build-fuzz
#
# With the option on, everything compiled in this build folder is instrumented for coverage and sanitized
# (-fsanitize=fuzzer-no-link,address,undefined; the harnesses link with -fsanitize=fuzzer), so a build folder
# is either a fuzzing one or a normal one. With it off (the default) this file only declares the option.
option(DEBRISBOX_FUZZ "Build the libFuzzer harnesses (clang only; instruments and sanitizes the whole build folder)" OFF)
if(NOT DEBRISBOX_FUZZ)
  return()
endif()

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
    "DEBRISBOX_FUZZ=ON needs clang (libFuzzer is part of clang's compiler-rt; Debian: clang, libclang-rt-14-dev), "
    "but this build folder uses ${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). The compiler of a build folder "
    "cannot be changed after its first configuration: configure a new one, e.g.\n"
    "  cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEBRISBOX_FUZZ=ON")
endif()

# This file is included at the end of CMakeLists.txt, after the project's targets are defined, so
# add_compile_options() (which only reaches targets created after it) would miss them; CMAKE_CXX_FLAGS and
# CMAKE_EXE_LINKER_FLAGS are read at the end of the directory and apply to every target in it.
#   fuzzer-no-link   coverage instrumentation for libFuzzer, without its main() (the library code);
#   no-recover       an undefined-behaviour report aborts, so that libFuzzer counts it as a crash;
#   _GLIBCXX_ASSERTIONS  bounds checks in libstdc++ (operator[], front(), ...) that ASan cannot see
#                        within a vector's capacity; it does not change the ABI.
string(APPEND CMAKE_CXX_FLAGS
       " -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
       " -fno-omit-frame-pointer -g -D_GLIBCXX_ASSERTIONS")
string(APPEND CMAKE_EXE_LINKER_FLAGS " -fsanitize=address,undefined")

# The harnesses link the core (debrisbox_core and debrisbox_base): the readers and the engine they feed. The
# renderer, the plots and the commands are not needed, so a fuzzing build compiles none of them (nor needs
# their libraries to link).
add_custom_target(fuzz)
foreach(harness fuzz_scene_loader fuzz_checkpoint fuzz_snapshots fuzz_state_files)
  add_executable(${harness} ${CMAKE_SOURCE_DIR}/tests/fuzz/${harness}.cpp)
  target_compile_options(${harness} PRIVATE ${DEBRISBOX_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${harness} PRIVATE debrisbox_core)
  add_dependencies(fuzz ${harness})
endforeach()

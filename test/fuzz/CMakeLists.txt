# The fuzz target of the file -> check -> parameterize -> checker path (fuzz_tube_file.cpp).
#  - fuzz_tube_file_replay: the target with a small main of our own (no libFuzzer), built
#    by any compiler; CTest fuzz_tube_file_bounded replays the seed corpus and every
#    regression, then runs seeded pseudo-random mutations for a bounded time.
#  - fuzz_tube_file: the real libFuzzer binary (clang only, CYLINDRICAL_BUILD_FUZZERS=ON),
#    with address and undefined-behaviour sanitizers; how to run it: README.md here.
option(CYLINDRICAL_BUILD_FUZZERS "Build the libFuzzer target (needs clang)" OFF)
set(CYLINDRICAL_FUZZ_SECONDS 40 CACHE STRING "Time budget of the CTest fuzz_tube_file_bounded")

add_executable(fuzz_tube_file_replay fuzz_tube_file.cpp fuzz_replay_main.cpp)
target_link_libraries(fuzz_tube_file_replay PRIVATE cylindrical_programs cylindrical_vtk)
add_test(NAME fuzz_tube_file_bounded
         COMMAND fuzz_tube_file_replay --seed 20261214 --mutations 1000000 --max-seconds ${CYLINDRICAL_FUZZ_SECONDS}
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(fuzz_tube_file_bounded PROPERTIES TIMEOUT 600)

# Regenerates corpus/ (not run by the build: the corpus is committed).
add_executable(fuzz_make_seed_corpus EXCLUDE_FROM_ALL make_seed_corpus.cpp)
target_link_libraries(fuzz_make_seed_corpus PRIVATE cylindrical_programs cylindrical_vtk)

if(CYLINDRICAL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CYLINDRICAL_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_executable(fuzz_tube_file fuzz_tube_file.cpp)
  target_link_libraries(fuzz_tube_file PRIVATE cylindrical_programs cylindrical_vtk)
  target_compile_options(fuzz_tube_file PRIVATE ${fuzz_flags})
  target_link_options(fuzz_tube_file PRIVATE ${fuzz_flags})
endif()

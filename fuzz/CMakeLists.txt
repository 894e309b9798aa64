# fuzz/ -- the fuzz harnesses (docs/verification.md).  Each harness source
# builds twice:
#  - fuzz_replay_<h> (every host build, any compiler): the harness with
#    replay_main.c; CTest test fuzz_corpus_<h> replays fuzz/corpus/<h>/ (in
#    host-asan under the sanitizers), so every corpus file is a regression
#    test whether or not libFuzzer is there;
#  - fuzz_<h> (only with -DIGI_FUZZ=ON and clang): linked with libFuzzer,
#    for `make fuzz`, which configures build/fuzz-double and build/fuzz-float
#    with clang and -fsanitize=fuzzer-no-link,address,undefined on all code.
# The filter API harness depends on the precision (igi_real); the scenario
# and stream ones do not, but run in every build all the same.
option(IGI_FUZZ "Build the libFuzzer harnesses (clang with libFuzzer)" OFF)

set(_igi_fuzz_corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
# harness name, source, libraries, compile definitions
set(_igi_fuzz_harnesses
  "scenario|fuzz_scenario.c|igi_sim_core|"
  "scenario_set|fuzz_scenario.c|igi_sim_core|FUZZ_SCENARIO_SETS"
  "stream|fuzz_stream.c|igi_stream|"
  "filter_api|fuzz_filter_api.c|igi_firmware|")

if(IGI_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IGI_FUZZ needs clang (libFuzzer); the compiler is ${CMAKE_C_COMPILER_ID}")
  endif()
  include(CheckCSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
  check_c_source_compiles(
    "#include <stddef.h>\n#include <stdint.h>\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n);\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }"
    IGI_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  if(NOT IGI_HAVE_LIBFUZZER)
    message(FATAL_ERROR "clang cannot link -fsanitize=fuzzer (Debian 12: apt-get install libclang-rt-14-dev)")
  endif()
  add_custom_target(fuzz_all)
endif()

foreach(_h IN LISTS _igi_fuzz_harnesses)
  string(REPLACE "|" ";" _h "${_h}")
  list(GET _h 0 _name)
  list(GET _h 1 _src)
  list(GET _h 2 _lib)
  list(LENGTH _h _len)
  set(_defs "")
  if(_len GREATER 3)
    list(GET _h 3 _defs)
  endif()
  if(NOT TARGET ${_lib})
    continue()
  endif()
  add_executable(fuzz_replay_${_name} ${_src} replay_main.c)
  target_link_libraries(fuzz_replay_${_name} PRIVATE igi_strict ${_lib} m)
  if(_defs)
    target_compile_definitions(fuzz_replay_${_name} PRIVATE ${_defs})
  endif()
  add_test(NAME fuzz_corpus_${_name}
           COMMAND fuzz_replay_${_name} "${_igi_fuzz_corpus}/${_name}")
  set_tests_properties(fuzz_corpus_${_name} PROPERTIES LABELS "fuzz;host;${IGI_PRECISION}"
                       TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "replay: [1-9][0-9]* input\\(s\\), every property held")
  if(IGI_FUZZ)
    add_executable(fuzz_${_name} ${_src})
    target_link_libraries(fuzz_${_name} PRIVATE igi_strict ${_lib} m)
    target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
    if(_defs)
      target_compile_definitions(fuzz_${_name} PRIVATE ${_defs})
    endif()
    set_target_properties(fuzz_${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
    add_dependencies(fuzz_all fuzz_${_name})
  endif()
endforeach()

# The replay's own error paths: a corpus that is not there, and an empty one,
# fail (so that a moved corpus cannot pass unseen).
if(TARGET fuzz_replay_stream)
  add_test(NAME fuzz_replay_refuses_a_missing_corpus
           COMMAND fuzz_replay_stream "${_igi_fuzz_corpus}/no-such-harness")
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/empty_corpus")
  add_test(NAME fuzz_replay_refuses_an_empty_corpus
           COMMAND fuzz_replay_stream "${CMAKE_CURRENT_BINARY_DIR}/empty_corpus")
  set_tests_properties(fuzz_replay_refuses_a_missing_corpus PROPERTIES
                       LABELS "fuzz;host;${IGI_PRECISION}"
                       PASS_REGULAR_EXPRESSION "no-such-harness: no such file or directory")
  set_tests_properties(fuzz_replay_refuses_an_empty_corpus PROPERTIES
                       LABELS "fuzz;host;${IGI_PRECISION}"
                       PASS_REGULAR_EXPRESSION "replay: no input replayed")
endif()

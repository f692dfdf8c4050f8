# libFuzzer targets of the parsers and decoders (AUTODRIVE_BUILD_FUZZERS; clang
# only). scripts/fuzz.sh configures build-fuzz/ with ASan + UBSan + coverage
# instrumentation of the libraries and runs each target on its seed corpus
# (corpus/<name>/) for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "AUTODRIVE_BUILD_FUZZERS needs clang (libFuzzer); CMAKE_CXX_COMPILER is ${CMAKE_CXX_COMPILER_ID}")
endif()

function(autodrive_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} autodrive_build_flags)
  target_compile_definitions(fuzz_${name} PRIVATE AUTODRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

autodrive_add_fuzzer(text_configs autodrive::vehicle autodrive::planning)
autodrive_add_fuzzer(config_files autodrive::sim)
autodrive_add_fuzzer(map_image autodrive::map)
autodrive_add_fuzzer(tpcap autodrive::map)
autodrive_add_fuzzer(dbc autodrive::hil)
autodrive_add_fuzzer(can autodrive::hil)

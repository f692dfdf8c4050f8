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
autodrive_add_fuzzer(socketcand autodrive::hil)

# stb: the map module links Debian's libstb (PkgConfig::STB), built without
# sanitizers or coverage. Here the same imported target stands for stb_impl.cpp
# (the implementations from the same headers, instrumented like the rest), so
# every target that reaches load_map links that instead; nothing links libstb,
# hence no second definition of stbi_*. yaml-cpp stays Debian's shared library
# (uninstrumented).
add_library(autodrive_fuzz_stb STATIC stb_impl.cpp)
target_include_directories(autodrive_fuzz_stb SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(autodrive_fuzz_stb PRIVATE autodrive_build_flags)
# Third-party code: its warnings are not ours. (stb 2.27's int overflow on a
# PNM header number of more than 10 digits, found here in 5 s, is kept from
# stb by map::load_map's own header check; its input is the seed
# corpus/map_image/pnm_width_overflow.pgm.)
# stb 2.27 copies a zero-length IDAT chunk that comes before any image data
# with memcpy(NULL, src, 0) (stbi__getn): UBSan's nonnull-attribute check
# aborts on it, found here in 20 s (seed corpus/map_image/png_empty_idat.png).
# A copy of no bytes reads and writes nothing, the PNG stays valid and decodes
# (or is refused) as in Debian's uninstrumented libstb, so that one check is
# off for stb's own code; every other check stays on.
set_source_files_properties(stb_impl.cpp PROPERTIES COMPILE_OPTIONS "-w;-fno-sanitize=nonnull-attribute")
set_target_properties(PkgConfig::STB PROPERTIES INTERFACE_LINK_LIBRARIES autodrive_fuzz_stb INTERFACE_LINK_OPTIONS ""
                                                INTERFACE_LINK_DIRECTORIES "")

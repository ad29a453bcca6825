# libFuzzer harnesses (BM_BUILD_FUZZERS, the fuzz preset): one executable per
# tests/fuzz/<name>_fuzz.cpp, seeded from corpus/<name>/, with the tokens of
# dict/<name>.dict (both written by make_corpus.py). scripts/fuzz builds
# and runs them. The libraries are built with -fsanitize=fuzzer-no-link (the
# preset's flags), so coverage reaches into our code; only the harnesses link
# libFuzzer's main.
add_library(bm_fuzz_files STATIC fuzz_files.cpp)
target_include_directories(bm_fuzz_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bm_fuzz_files PRIVATE bm_warnings)
file(GLOB harness_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source IN LISTS harness_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE bm_fuzz_files bm_cli_lib bm_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()

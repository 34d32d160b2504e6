# libFuzzer targets (VANTAGE_FUZZ, clang): each loader and parser of untrusted input, with a
# seed corpus from tests/data and demos/ and a dictionary (run.sh). CTest runs each for
# VANTAGE_FUZZ_SECONDS (30 by default); docs/SECURITY.md has the long runs.
set(VANTAGE_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs under CTest")
function(vantage_add_fuzzer name)
  cmake_parse_arguments(ARG "" "DICT" "DEPENDS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPENDS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE VANTAGE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                                  VANTAGE_DEMOS_DIR="${PROJECT_SOURCE_DIR}/demos")
  vantage_target_warnings(fuzz_${name})
  add_test(NAME fuzz.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${name} $<TARGET_FILE:fuzz_${name}>
                   ${VANTAGE_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

vantage_add_fuzzer(gltf DEPENDS vantage_asset)
vantage_add_fuzzer(viewspace DEPENDS vantage_io)
vantage_add_fuzzer(scene DEPENDS vantage_io)
vantage_add_fuzzer(cli_args DEPENDS vantage_cli)
vantage_add_fuzzer(output_name DEPENDS vantage_cli)

# The fuzz targets of tools/fuzz in the test suite: the committed corpus replayed through
# each target's entry point in the main build (any compiler), and a short run of
# libFuzzer itself (clang, tools/fuzz/run_fuzz.sh: its own build folder, 5 s per target
# from the committed corpus, compiled at -O0: half the compile time of -O1, and 5 s are a
# smoke test, not a campaign).
foreach(target scenario forecast_schedule)
  add_test(NAME fuzz_corpus_${target}
           COMMAND ifom_fuzz_${target}_replay ${PROJECT_SOURCE_DIR}/tools/fuzz/corpus/${target})
  set_tests_properties(fuzz_corpus_${target} PROPERTIES LABELS unit)
endforeach()
add_test(NAME fuzz_short_run COMMAND ${PROJECT_SOURCE_DIR}/tools/fuzz/run_fuzz.sh --build-dir
                                     ${PROJECT_BINARY_DIR}/fuzz --time 5 --opt 0)
set_tests_properties(fuzz_short_run PROPERTIES LABELS fuzz TIMEOUT 900 COST 1000)

# libFuzzer targets, one per config reader (docs/robustness.md). Built only with
# -DVOIDSPAN_FUZZ=ON and clang, which instruments the whole build for coverage with
# ASan and UBSan (top-level CMakeLists.txt). Each target gets a seed corpus at
# configure time, build-fuzz/tests/fuzz/corpus_<name>/, copied from the examples and
# the invalid configs of the CLI tests; libFuzzer adds what it finds there.
#
# voidspan_fuzz_target(NAME SEEDS glob...): the target fuzz_NAME from fuzz_NAME.cpp.
# A new reader joins with one such line (and its fuzz_<kind>_config.cpp, see fuzz_config.h).
function(voidspan_fuzz_target name)
  cmake_parse_arguments(F "" "" "SEEDS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE voidspan_cli voidspan_warnings)
  target_compile_definitions(fuzz_${name} PRIVATE VOIDSPAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${corpus})
  foreach(glob ${F_SEEDS})
    file(GLOB seeds ${glob})
    file(COPY ${seeds} DESTINATION ${corpus})
  endforeach()
endfunction()

set(examples ${PROJECT_SOURCE_DIR}/data/examples)
set(cli_cases ${PROJECT_SOURCE_DIR}/tests/cli)
# regressions/: inputs that once crashed a target (<kind>_<what>.json), replayed first
# by every run since libFuzzer starts by running its corpus.
set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
voidspan_fuzz_target(design_config SEEDS ${examples}/*design*.json ${cli_cases}/bad/*.json ${regressions}/design_*)
voidspan_fuzz_target(scene_config SEEDS ${examples}/*scene*.json ${examples}/bench_packed_*.json
                     ${examples}/bench_clusters_*.json ${cli_cases}/scenes/*.json ${regressions}/scene_*)
voidspan_fuzz_target(triaxial_config SEEDS ${examples}/*triaxial*.json ${cli_cases}/triaxial/*.json
                     ${regressions}/triaxial_*)
voidspan_fuzz_target(calibrate_config SEEDS ${examples}/*calibrat*.json ${regressions}/calibrate_*)
voidspan_fuzz_target(compare_config SEEDS ${examples}/*compare*.json ${regressions}/compare_*)

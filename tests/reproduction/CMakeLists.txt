# The reproduction campaign in its tiny --quick form (reproduction/README.md): every
# geometry, the analysis, the fits, the figures and the generated report, from
# scratch (--redo), with the executables of this build. About 2-3 minutes on 2 cores.
add_test(NAME reproduction_quick
         COMMAND bash ${PROJECT_SOURCE_DIR}/reproduction/run.sh --quick --redo --no-build
                 --build-dir ${CMAKE_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/out-quick)
# The bed cache is the test's own, not ~/.cache/dilatant (a rerun reuses its beds).
set_tests_properties(reproduction_quick PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS "slow;reproduction"
                     ENVIRONMENT "DILATANT_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/out-quick-cache")

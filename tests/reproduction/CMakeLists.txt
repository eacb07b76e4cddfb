# The reproduction campaign's workflow (reproduction/README.md), with the executables of
# this build. Python: Debian's /usr/bin/python3 with numpy; Snakemake: Debian's snakemake.
set(repro_python /usr/bin/python3)
set(repro_dir ${CMAKE_CURRENT_BINARY_DIR})
dilatant_timeout(timeout_120 120)
dilatant_timeout(timeout_600 600)
dilatant_timeout(timeout_900 900)

# Unit tests of the Python parts: steady-state tests, block bootstrap, fits, stored checkpoint.
add_test(NAME reproduction_workflow_unit COMMAND ${repro_python} ${CMAKE_CURRENT_SOURCE_DIR}/workflow_test.py)

# Snakemake's dry run of every profile plans every simulation, analysis step and the
# report; the study profile also through the Slurm profile (reproduction/profiles/slurm).
foreach(profile quick short study)
  add_test(NAME reproduction_dry_run_${profile}
           COMMAND ${repro_python} ${CMAKE_CURRENT_SOURCE_DIR}/dry_run_test.py ${profile} ${CMAKE_BINARY_DIR}
                   ${repro_dir}/dry-${profile})
endforeach()
add_test(NAME reproduction_dry_run_study_slurm
         COMMAND ${repro_python} ${CMAKE_CURRENT_SOURCE_DIR}/dry_run_test.py study ${CMAKE_BINARY_DIR}
                 ${repro_dir}/dry-study-slurm --slurm)
set_tests_properties(reproduction_dry_run_quick reproduction_dry_run_short reproduction_dry_run_study
                     reproduction_dry_run_study_slurm PROPERTIES TIMEOUT ${timeout_120} LABELS "reproduction")

# A run stopped by SIGTERM continues from its stored checkpoint on a fresh work
# directory with the uninterrupted run's results, byte for byte; a run in a Slurm job stops
# at its limit. Three quick cells, about 60 s of CPU (40 s on a quiet machine).
add_test(NAME reproduction_resume
         COMMAND ${repro_python} ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.py ${CMAKE_BINARY_DIR} ${repro_dir}/resume)
set_tests_properties(reproduction_resume PROPERTIES TIMEOUT ${timeout_600} LABELS "slow;reproduction")

# The quick profile for real through Snakemake (reproduction/run.sh --quick), from scratch:
# every geometry, the analysis, the block fits, the figures and the report; then the
# stored results are checked; then a fresh clone's invocation on a copy of the stored
# results (no frames) makes the analysis and the report from the stored profiles. About 110 s of CPU: 3-4 minutes on 2 cores under a load
# of 4, 9 minutes under a load of 12.
add_test(NAME reproduction_quick
         COMMAND bash -c "rm -rf '${repro_dir}/quick' && mkdir -p '${repro_dir}/quick' && \
bash '${PROJECT_SOURCE_DIR}/reproduction/run.sh' --quick --no-build --build-dir '${CMAKE_BINARY_DIR}' \
--work '${repro_dir}/quick/work' --results '${repro_dir}/quick/results' --docdir '${repro_dir}/quick/docs' \
-- --directory '${repro_dir}/quick' --quiet && \
${repro_python} '${CMAKE_CURRENT_SOURCE_DIR}/quick_check.py' '${repro_dir}/quick/work' '${repro_dir}/quick/results' && \
mkdir -p '${repro_dir}/quick/fresh' && cp -r '${repro_dir}/quick/results' '${repro_dir}/quick/fresh/results' && \
bash '${PROJECT_SOURCE_DIR}/reproduction/run.sh' --quick --no-build --build-dir '${CMAKE_BINARY_DIR}' \
--work '${repro_dir}/quick/fresh/work' --results '${repro_dir}/quick/fresh/results' \
--docdir '${repro_dir}/quick/fresh/docs' -- --directory '${repro_dir}/quick/fresh' --quiet && \
${repro_python} '${CMAKE_CURRENT_SOURCE_DIR}/quick_check.py' --fresh '${repro_dir}/quick/fresh/work' \
'${repro_dir}/quick/fresh/results'")
# The bed cache is the test's own, not ~/.cache/dilatant (a rerun reuses its beds).
set_tests_properties(reproduction_quick PROPERTIES TIMEOUT ${timeout_900} RUN_SERIAL TRUE LABELS "slow;reproduction"
                     ENVIRONMENT "DILATANT_CACHE_DIR=${repro_dir}/quick-cache")

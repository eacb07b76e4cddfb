# Python-side tests, run by Debian's /usr/bin/python3 (exit 77: skipped, e.g. no
# matplotlib or h5py). The frame-file ones share one small shear-cell run (400
# particles, 2000 steps, 3 frames: about a second) and its analysis.
set(DILATANT_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, h5py and matplotlib for the tests")
add_test(NAME python_plot_profiles
         COMMAND ${DILATANT_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_profiles_test.py
                 ${PROJECT_SOURCE_DIR}/analysis/plot_profiles.py)
set_tests_properties(python_plot_profiles PROPERTIES SKIP_RETURN_CODE 77)

set(small_run ${CMAKE_CURRENT_BINARY_DIR}/small-run)
dilatant_timeout(python_timeout 300)
add_test(NAME python_small_run
         COMMAND bash -c "rm -rf '${small_run}' && \
'$<TARGET_FILE:dilatant-shear-cell>' --out '${small_run}/cell' --set particles.count=400 \
--set shear_cell.length_x=4e-3 --set shear_cell.length_y=4e-3 --steps 2000 --frame-every 0.001 --quiet && \
'$<TARGET_FILE:dilatant-analyze>' '${small_run}/cell/frames.h5' --out '${small_run}/analysis' --bootstrap 20 \
>/dev/null")
set_tests_properties(python_small_run PROPERTIES FIXTURES_SETUP small_run)

add_test(NAME python_xdmf_sidecar
         COMMAND ${DILATANT_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/xdmf_test.py ${small_run}/cell)
add_test(NAME python_frames_module
         COMMAND ${DILATANT_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/frames_module_test.py
                 ${PROJECT_BINARY_DIR}/share/dilatant/python ${small_run}/cell ${small_run}/analysis)
set_tests_properties(python_xdmf_sidecar python_frames_module PROPERTIES
                     FIXTURES_REQUIRED small_run SKIP_RETURN_CODE 77 TIMEOUT ${python_timeout})

add_test(NAME doc_references
         COMMAND ${DILATANT_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/doc_references_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(doc_references PROPERTIES SKIP_RETURN_CODE 77)

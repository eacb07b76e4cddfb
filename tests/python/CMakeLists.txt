# Python-side tests, run by Debian's /usr/bin/python3 (exit 77: skipped, e.g. no matplotlib).
set(DILATANT_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, h5py and matplotlib for the tests")
add_test(NAME python_plot_profiles
         COMMAND ${DILATANT_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_profiles_test.py
                 ${PROJECT_SOURCE_DIR}/analysis/plot_profiles.py)
set_tests_properties(python_plot_profiles PROPERTIES SKIP_RETURN_CODE 77)


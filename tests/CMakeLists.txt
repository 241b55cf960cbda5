find_package(GTest REQUIRED)
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS src/*.cpp src/lowrank/*.cpp elements/*.cpp elements/wri/*.cpp elements/wri/*/*.cpp)
add_executable(unit_tests ${UNIT_SOURCES})
target_link_libraries(unit_tests PRIVATE writcl GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE WRISEES_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
target_include_directories(unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/elements/wri ${CMAKE_CURRENT_SOURCE_DIR}/elements/wri)
include(GoogleTest)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# Tcl regression scripts: each runs in wrisees and fails by raising a Tcl error.
file(GLOB TCL_TESTS CONFIGURE_DEPENDS tcl/test_*.tcl)
foreach(script ${TCL_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME tcl.${name} COMMAND wrisees ${script} ${CMAKE_CURRENT_BINARY_DIR}/tcl_out
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tcl)
  # A hang must fail; a sanitizer Debug build runs the AD-heavy scripts (test_bpts trains
  # networks on CTS samples) 50-100x slower than Release, hence its longer limit.
  if(WRISEES_SANITIZE)
    set_tests_properties(tcl.${name} PROPERTIES TIMEOUT 1800)
  else()
    set_tests_properties(tcl.${name} PROPERTIES TIMEOUT 300)
  endif()
endforeach()
# The fuzz script is also run on the sanitizer build by .ci/run (ctest -L fuzz).
set_tests_properties(tcl.test_fuzz PROPERTIES LABELS fuzz)
# Careless and hostile input to what users run (bad files, unfinished runs, absurd options).
set_tests_properties(tcl.test_hardening tcl.test_safety_report tcl.test_irregularity tcl.test_bpts_inputs
                     tcl.test_tool_inputs tcl.test_user_models tcl.test_ml95_vehicle PROPERTIES LABELS hardening)

# The study's Slurm engine on a real Slurm (tools/slurm_local.sh; .ci/run starts one): skipped
# (77) when none answers, unless WRISEES_REQUIRE_SLURM is set.
set_tests_properties(tcl.test_study_slurm PROPERTIES LABELS slurm SKIP_RETURN_CODE 77)

# The differential corpus (docs/compatibility.md): user-style scripts run with the fast paths and
# with -fullFactor, each compared with OpenSees' committed outputs (tests/corpus/oracle/) and with
# the other run.
file(GLOB CORPUS_SCRIPTS CONFIGURE_DEPENDS corpus/*.tcl)
list(FILTER CORPUS_SCRIPTS EXCLUDE REGEX "/check\\.tcl$")
foreach(script ${CORPUS_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME corpus.${name}
           COMMAND wrisees ${CMAKE_CURRENT_SOURCE_DIR}/corpus/check.tcl ${script}
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus_out/${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(WRISEES_SANITIZE)
    set_tests_properties(corpus.${name} PROPERTIES LABELS corpus TIMEOUT 1800)
  else()
    set_tests_properties(corpus.${name} PROPERTIES LABELS corpus TIMEOUT 300)
  endif()
endforeach()

# The Python module (docs/python.md): pytest over tests/python with the interpreter CMake found
# (Debian's python3 with python3-pytest and python3-numpy). In the sanitizer build Python loads
# the instrumented module with the sanitizer runtime preloaded.
if(WRISEES_PYTHON)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE WRISEES_PYTEST_MISSING
                  OUTPUT_QUIET ERROR_QUIET)
  if(WRISEES_PYTEST_MISSING)
    message(STATUS "wrisees: ${Python_EXECUTABLE} has no pytest or numpy (python3-pytest, python3-numpy): "
                   "the Python tests are not added")
  else()
    set(WRISEES_PY_ENV "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1"
        "WRISEES_EXE=$<TARGET_FILE:wrisees>" "WRISEES_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/python_out")
    if(WRISEES_SANITIZE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE WRISEES_ASAN_LIB
                      OUTPUT_STRIP_TRAILING_WHITESPACE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE WRISEES_UBSAN_LIB
                      OUTPUT_STRIP_TRAILING_WHITESPACE)
      # Python's own allocations are not the project's: no leak report
      list(APPEND WRISEES_PY_ENV "LD_PRELOAD=${WRISEES_ASAN_LIB}:${WRISEES_UBSAN_LIB}" "ASAN_OPTIONS=detect_leaks=0")
    endif()
    add_test(NAME python.pytest
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${WRISEES_PY_ENV}" LABELS python TIMEOUT 900)
  endif()
endif()

# WRI.so in OpenSees vs wrisees (tests/opensees): skipped (code 77) unless the plugin is built
# and an OpenSees executable is configured; CI configures neither.
add_test(NAME opensees.test_plugin
         COMMAND wrisees ${CMAKE_CURRENT_SOURCE_DIR}/opensees/test_plugin.tcl
                 ${CMAKE_CURRENT_BINARY_DIR}/opensees_out "${WRISEES_OPENSEES_EXE}" ${CMAKE_BINARY_DIR})
set_tests_properties(opensees.test_plugin PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# The Manchester contact benchmark A-2.2 against CONTACT's exact results, at the levels the
# 3D contact search reaches (docs/contact-theory.md §8).
add_test(NAME examples.manchester_a22
         COMMAND manchester_a22 ${CMAKE_SOURCE_DIR}/examples/benchmarks/manchester_a22/reference_a22.csv
                 ${CMAKE_CURRENT_BINARY_DIR}/manchester-benchmark.md --check)
set_tests_properties(examples.manchester_a22 PROPERTIES TIMEOUT 300)

# SPDX-License-Identifier: BSD-3-Clause
# The Python module `mcdpr` (pybind11), built into build/python with its type stubs; its tests
# run with pytest under ctest.
add_library(mcdpr_python MODULE mcdpr_python.cpp)
target_link_libraries(mcdpr_python PRIVATE pybind11::module mcdpr::core mcdpr::io mcdpr::report mcdpr::ipopt)
set_target_properties(mcdpr_python PROPERTIES OUTPUT_NAME mcdpr PREFIX ""
  SUFFIX "${PYTHON_MODULE_EXTENSION}" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden)
target_compile_options(mcdpr_python PRIVATE ${MCDPR_WARNINGS})
if(MCDPR_BUILD_SIMULATION)
  target_link_libraries(mcdpr_python PRIVATE mcdpr::sim)
  target_compile_definitions(mcdpr_python PRIVATE MCDPR_WITH_SIMULATION=1)
endif()
configure_file(mcdpr.pyi ${CMAKE_CURRENT_BINARY_DIR}/mcdpr.pyi COPYONLY)

if(MCDPR_BUILD_TESTS)
  execute_process(COMMAND ${PYTHON_EXECUTABLE} -c "import pytest, numpy"
    RESULT_VARIABLE python_tests OUTPUT_QUIET ERROR_QUIET)
  if(NOT python_tests EQUAL 0)
    message(FATAL_ERROR "The Python tests need python3-pytest and python3-numpy (scripts/setup.sh "
      "installs them), or -DMCDPR_BUILD_PYTHON=OFF")
  endif()
  add_test(NAME Python.pytest
    COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.pytest PROPERTIES LABELS python ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MCDPR_EXAMPLES_DIR=${CMAKE_SOURCE_DIR}/examples;MCDPR_BINARY=$<TARGET_FILE:mcdpr>")
endif()

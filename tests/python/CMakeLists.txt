# pytest suite of the Python module (label python), one ctest per test file, run by
# the system interpreter against build/python and the command-line tools it compares with.
file(GLOB _python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_file ${_python_tests})
  get_filename_component(_name ${_file} NAME_WE)
  add_test(NAME python_${_name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_file}
    WORKING_DIRECTORY ${COGRASP_SOURCE_DIR})
  set_tests_properties(python_${_name} PROPERTIES
    LABELS python
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;COGRASP_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()

# `cmake --build B --target cograsp_python_tests` builds what `ctest -L python` needs:
# the module and the tools its tests compare with.
add_custom_target(cograsp_python_tests)
add_dependencies(cograsp_python_tests cograsp_python cograsp-quality cograsp-grasp cograsp-plan)

# The Python package `cograsp` (see README.md): build/python/cograsp/ holds the
# pure-Python part (__init__.py) and the pybind11 extension _core. Put build/python on
# PYTHONPATH, or `pip install .` from the source tree (setup.py drives this file).
pybind11_add_module(cograsp_python MODULE NO_EXTRAS
  src/module.cc
  src/convert.cc
  src/quality_spec.cc
  src/trial_runner.cc)
set_target_properties(cograsp_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/cograsp
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(cograsp_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cograsp_python PRIVATE
  cograsp_planning cograsp_grasp_report cograsp_quality nlohmann_json::nlohmann_json)
cograsp_warnings(cograsp_python)

# The pure-Python files, copied at configure time (edit them in python/cograsp/).
foreach(file __init__.py)
  configure_file(cograsp/${file} ${CMAKE_BINARY_DIR}/python/cograsp/${file} COPYONLY)
endforeach()

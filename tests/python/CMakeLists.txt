# The Python tests (pytest), the example scripts and the notebook, run with
# the interpreter the module was built for (Debian's python3 in CI and in
# scripts/build.sh) and the package in build/python. Label: python.
set(env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "VOXFLOW_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "VOXFLOW_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  "PYDEVD_DISABLE_FILE_VALIDATION=1"
  # Jupyter starts the notebook's kernel as `python3` from PATH: make that the same interpreter.
  "PATH=${VOXFLOW_PYTHON_BIN_DIR}:$ENV{PATH}")

file(GLOB pytest_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS pytest_files)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${VOXFLOW_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT "${env}")
endforeach()

# The examples run as a user runs them, writing into a scratch folder.
file(GLOB example_scripts CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
foreach(script IN LISTS example_scripts)
  get_filename_component(name ${script} NAME_WE)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/examples/${name})
  file(MAKE_DIRECTORY ${out})
  add_test(NAME python.example.${name} COMMAND ${VOXFLOW_PYTHON_EXECUTABLE} ${script} --out ${out}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.example.${name} PROPERTIES LABELS python ENVIRONMENT "${env}")
endforeach()

file(GLOB notebooks CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.ipynb)
foreach(nb IN LISTS notebooks)
  get_filename_component(name ${nb} NAME_WE)
  add_test(NAME python.notebook.${name}
           COMMAND ${VOXFLOW_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py ${nb}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/examples/python)
  set_tests_properties(python.notebook.${name} PROPERTIES LABELS python ENVIRONMENT "${env}")
endforeach()

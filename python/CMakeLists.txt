# The Python package: build/python/sepdyn/ holds __init__.py and the compiled _sepdyn module, so
# PYTHONPATH=build/python makes `import sepdyn` work from the build tree (docs/python.md).
pybind11_add_module(_sepdyn NO_EXTRAS module.cpp)  # no LTO: the library is built without it
target_link_libraries(_sepdyn PRIVATE sepdyn sepdyn_options)
set(SEPDYN_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/sepdyn)
set_target_properties(_sepdyn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SEPDYN_PYTHON_DIR})
# the package's Python half copied whenever it changes (a step after the module's link ran only
# when the module was relinked, and left an edited __init__.py out of the build tree)
add_custom_command(OUTPUT ${SEPDYN_PYTHON_DIR}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SEPDYN_PYTHON_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/sepdyn/__init__.py
          ${SEPDYN_PYTHON_DIR}/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sepdyn/__init__.py
  COMMENT "Python package in ${SEPDYN_PYTHON_DIR}")
add_custom_target(sepdyn_python_package ALL DEPENDS ${SEPDYN_PYTHON_DIR}/__init__.py)
add_dependencies(_sepdyn sepdyn_python_package)

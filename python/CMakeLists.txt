# The Python module, into build/python/ (PYTHONPATH=build/python python3 -c "import surface_partitioning").
# Needs pybind11 (Debian: pybind11-dev, python3-pybind11); skipped with a message without it.
# Debian's python3 by default (numpy, gmsh and the tests are there); -DPython3_EXECUTABLE=...
# builds for another interpreter.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Surface_partitioning: pybind11 or the Python headers not found, no Python module "
                 "(apt-get install pybind11-dev python3-dev)")
  return()
endif()
pybind11_add_module(surface_partitioning_python MODULE surface_partitioning_python.cpp)
target_link_libraries(surface_partitioning_python PRIVATE CGAL::Surface_partitioning)
target_compile_options(surface_partitioning_python PRIVATE -Wall -Wextra)
set_target_properties(surface_partitioning_python PROPERTIES
  OUTPUT_NAME surface_partitioning
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
set(SP_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)

# The Python module cylindrical_parameterization (pybind11, NumPy), built into
# build/python/ and installed into the interpreter's own site-packages layout.
# Debian's interpreter is the one with NumPy here: /usr/bin/python3 unless told otherwise
# (a pyenv or venv python3 first on PATH would be found first, and may lack NumPy).
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the module and its tests")
endif()
find_package(Python 3.7 QUIET COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python module: off (needs pybind11 and Python with NumPy; Debian: pybind11-dev python3-dev "
                 "python3-numpy, see cmake/install_dependencies.sh)")
  return()
endif()
message(STATUS "Python module: ${Python_EXECUTABLE} (Python ${Python_VERSION}, NumPy ${Python_NumPy_VERSION}, "
               "pybind11 ${pybind11_VERSION})")

pybind11_add_module(cylindrical_parameterization_python MODULE module.cpp)
set_target_properties(cylindrical_parameterization_python PROPERTIES
  OUTPUT_NAME cylindrical_parameterization
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# tools/: the solver-thread setting the module shares with the command-line tool
target_include_directories(cylindrical_parameterization_python PRIVATE ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(cylindrical_parameterization_python PRIVATE cylindrical_programs ${CMAKE_DL_LIBS})

# Debian installs modules in lib/python3/dist-packages (its deb_system scheme), other
# interpreters in their posix_prefix platlib: asked of the interpreter, relative to the prefix.
if(NOT CYLINDRICAL_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c
      "import sysconfig as s; n = 'deb_system' if 'deb_system' in s.get_scheme_names() else 'posix_prefix'; print(s.get_path('platlib', n, vars={'base': '', 'platbase': ''}).lstrip('/'))"
    OUTPUT_VARIABLE python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(CYLINDRICAL_PYTHON_INSTALL_DIR ${python_platlib} CACHE STRING "Where the module is installed, under the prefix")
endif()
install(TARGETS cylindrical_parameterization_python LIBRARY DESTINATION ${CYLINDRICAL_PYTHON_INSTALL_DIR})

# The tests compare the module with the command-line tool: both must be built.
if(CYLINDRICAL_BUILD_TESTS AND TARGET cylindrical_parameterization AND TARGET generate_tube)
  add_test(NAME python_bindings
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/test/python)
  set_tests_properties(python_bindings PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CYLINDRICAL_TOOL=$<TARGET_FILE:cylindrical_parameterization>;CYLINDRICAL_GENERATE_TUBE=$<TARGET_FILE:generate_tube>"
    TIMEOUT 120)
endif()

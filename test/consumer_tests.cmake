# The package as a user outside the tree gets it: `cmake --install` into a temporary
# prefix, a project of its own with find_package(CGAL_Cylindrical_parameterization) and
# CGAL::Cylindrical_parameterization (test/consumer/), built and run; once as it is, once
# under AddressSanitizer.
# The plain run also imports the installed Python module from the prefix alone.
foreach(variant plain asan)
  set(flags "")
  set(python "")
  if(variant STREQUAL "asan")
    set(flags "-fsanitize=address -fno-omit-frame-pointer")
  elseif(TARGET cylindrical_parameterization_python)
    set(python "-DPYTHON=${Python_EXECUTABLE}" "-DPYTHON_DIR=${CYLINDRICAL_PYTHON_INSTALL_DIR}")
  endif()
  add_test(NAME consumer_find_package_${variant}
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_LIST_DIR}/consumer
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/consumer_${variant}
                   "-DCXX_FLAGS=${flags}" ${python}
                   -P ${CMAKE_CURRENT_LIST_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(consumer_find_package_${variant} PROPERTIES TIMEOUT 900)
endforeach()

# Installs the package from BUILD_DIR into WORK_DIR/prefix, then configures, builds and
# runs the consumer project in SOURCE_DIR against that prefix alone, with CXX_FLAGS.
# Run by CTest as `cmake -D... -P run_consumer.cmake`; any failing step fails the test.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "consumer test: ${what} failed (${status})")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
run_step("installing the package" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run_step("configuring the consumer" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
         -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix"
         "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CXX_FLAGS}")
run_step("building the consumer" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run_step("running the consumer" "${WORK_DIR}/build/consumer")
# PYTHON, PYTHON_DIR (under the prefix): the installed module imports and maps a tube from there
if(PYTHON)
  run_step("importing the installed Python module" "${CMAKE_COMMAND}" -E env "PYTHONPATH=${WORK_DIR}/prefix/${PYTHON_DIR}"
           "${PYTHON}" -c "import sys, numpy as np, cylindrical_parameterization as cp
assert cp.__file__.startswith(sys.argv[1]), cp.__file__
n, rings = 12, 5
t = np.arange(n) * 2 * np.pi / n
v = np.array([[np.cos(a), np.sin(a), z] for z in range(rings) for a in t])
f = [[r * n + i, r * n + (i + 1) % n, (r + 1) * n + i] for r in range(rings - 1) for i in range(n)]
f += [[r * n + (i + 1) % n, (r + 1) * n + (i + 1) % n, (r + 1) * n + i] for r in range(rings - 1) for i in range(n)]
m = cp.parameterize(v, np.array(f))
assert cp.check_map(v, np.array(f), m).ok
print('installed module', cp.__file__, 'height', m.height)" "${WORK_DIR}/prefix")
endif()

# Benchmark binaries: they print numbers and assert nothing (see README.md here).

# The whole command-line tool at growing sizes, linear and progressive methods.
add_executable(cylindrical_scaling_benchmark scaling_benchmark.cpp)
target_link_libraries(cylindrical_scaling_benchmark PRIVATE cylindrical_tool_support)
target_compile_definitions(cylindrical_scaling_benchmark PRIVATE
  CYLINDRICAL_TOOL_PATH="$<TARGET_FILE:cylindrical_parameterization>")
add_dependencies(cylindrical_scaling_benchmark cylindrical_parameterization)

# The paper's Table 1 against the cut-and-glue baseline, every method on every mesh.
add_executable(cylindrical_benchmark_table benchmark_table.cpp)
target_link_libraries(cylindrical_benchmark_table PRIVATE cylindrical_programs)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  # Point location and geometry images (README.md, "Sampling").
  add_executable(cylindrical_sampling_benchmark sampling_benchmark.cpp)
  target_link_libraries(cylindrical_sampling_benchmark PRIVATE cylindrical_programs benchmark::benchmark)
  # The hot kernels of the progressive method: local optimization, kernel clip, vertex split.
  add_executable(cylindrical_kernel_microbenchmarks kernel_microbenchmarks.cpp)
  target_link_libraries(cylindrical_kernel_microbenchmarks PRIVATE cylindrical_programs benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev): no microbenchmarks")
endif()

# The stretch-optimal height against the automatic one, the tool side by side on real scans.
add_executable(cylindrical_height_benchmark height_benchmark.cpp)
target_link_libraries(cylindrical_height_benchmark PRIVATE cylindrical_programs)
target_compile_definitions(cylindrical_height_benchmark PRIVATE
  CYLINDRICAL_TOOL_PATH="$<TARGET_FILE:cylindrical_parameterization>")
add_dependencies(cylindrical_height_benchmark cylindrical_parameterization)

# The design choices of the optimal height, in-process (the manual's figures).
add_executable(cylindrical_height_design_benchmark height_design_benchmark.cpp)
target_link_libraries(cylindrical_height_design_benchmark PRIVATE cylindrical_programs)

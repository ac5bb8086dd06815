# The manual's examples: small programs, one idea each, built and run by CTest.
foreach(example simple_cylindrical_parameterization linear_or_progressive check_and_repair_tube)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE cylindrical_programs)
  add_test(NAME example_${example} COMMAND ${example})
endforeach()

# The command-line tool and the small examples of the manual.
add_executable(cylindrical_parameterization cylindrical_parameterization.cpp)
target_link_libraries(cylindrical_parameterization PRIVATE cylindrical_programs ${CMAKE_DL_LIBS})

add_executable(generate_tube generate_tube.cpp)
target_link_libraries(generate_tube PRIVATE cylindrical_programs)

# The pictures of the manual's sampling section (doc/figures/).
add_executable(sampling_pictures sampling_pictures.cpp)
target_link_libraries(sampling_pictures PRIVATE cylindrical_programs)

# The manual's examples: built and run by CTest, each one idea.
foreach(example simple_cylindrical_parameterization linear_or_progressive check_and_repair_tube)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE cylindrical_programs)
  add_test(NAME example_${example} COMMAND ${example})
endforeach()

# The command-line tool and the small examples of the manual.
add_executable(cylindrical_parameterization cylindrical_parameterization.cpp)
target_link_libraries(cylindrical_parameterization PRIVATE cylindrical_programs)

add_executable(generate_tube generate_tube.cpp)
target_link_libraries(generate_tube PRIVATE cylindrical_programs)

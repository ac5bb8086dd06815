# The command-line tool, the tube generator and the program that draws the manual's
# sampling pictures: programs of the project, not part of the installed library.
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)

# What the tool's own headers need (the option parser, the JSON writer); the tests that
# include those headers link it too.
add_library(cylindrical_tool_support INTERFACE)
target_link_libraries(cylindrical_tool_support INTERFACE cylindrical_programs Boost::program_options
                      nlohmann_json::nlohmann_json)

add_executable(cylindrical_parameterization cylindrical_parameterization.cpp)
target_link_libraries(cylindrical_parameterization PRIVATE cylindrical_tool_support ${CMAKE_DL_LIBS})

# VTK (when found): .vtp and .vtk inputs and .vtp outputs, in a module next to the tool
# that it loads only for those files (VTK_formats.h says why).
if(CYLINDRICAL_HAVE_VTK)
  add_library(cylindrical_parameterization_vtk MODULE vtk_formats_module.cpp)
  target_link_libraries(cylindrical_parameterization_vtk PRIVATE cylindrical_programs cylindrical_vtk)
  set_target_properties(cylindrical_parameterization_vtk PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  target_compile_definitions(cylindrical_parameterization PRIVATE CYLINDRICAL_TOOL_VTK_MODULE)
  add_dependencies(cylindrical_parameterization cylindrical_parameterization_vtk)
endif()

add_executable(generate_tube generate_tube.cpp)
target_link_libraries(generate_tube PRIVATE cylindrical_programs)

# The pictures of the manual's sampling section (doc/figures/).
add_executable(sampling_pictures sampling_pictures.cpp)
target_link_libraries(sampling_pictures PRIVATE cylindrical_programs)

# The picture of the manual's worked example of a map that carries an array.
if(CYLINDRICAL_HAVE_VTK)
  add_executable(vessel_pictures vessel_pictures.cpp)
  target_link_libraries(vessel_pictures PRIVATE cylindrical_programs cylindrical_vtk)
endif()

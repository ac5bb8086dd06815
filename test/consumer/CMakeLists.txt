# A program outside the package's tree, as a user writes it: it finds the installed
# package and links its one target. The suite's CTest consumer_* installs the package
# into a temporary prefix, configures and builds this project against it, and runs it.
cmake_minimum_required(VERSION 3.16)
project(Cylindrical_parameterization_consumer LANGUAGES CXX)

find_package(CGAL_Cylindrical_parameterization REQUIRED)

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Cylindrical_parameterization)

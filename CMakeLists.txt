# Cylindrical parameterization of tubular surfaces: a header-only CGAL package.
# The library is an INTERFACE target; tests, examples (with the command-line tool)
# and benchmarks are built when their dependencies are found.
cmake_minimum_required(VERSION 3.16)
project(CGAL_Cylindrical_parameterization VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# CGAL otherwise warns about (and may slow down) a non-Release build type.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

option(CYLINDRICAL_BUILD_TESTS "Build the test suite" ON)
option(CYLINDRICAL_BUILD_EXAMPLES "Build the manual's examples" ON)
option(CYLINDRICAL_BUILD_TOOLS "Build the command-line tool and the tube generator" ON)
option(CYLINDRICAL_BUILD_BENCHMARKS "Build the benchmark binaries" ON)
option(CYLINDRICAL_BUILD_PYTHON "Build the Python module (when pybind11 and NumPy are found)" ON)
option(CYLINDRICAL_USE_CHOLMOD "Use SuiteSparse CHOLMOD for sparse Cholesky when found" ON)
option(CYLINDRICAL_USE_VTK "Read and write VTK files (.vtp, .vtk) when VTK is found" ON)
option(CYLINDRICAL_USE_TBB "Run the progressive method's passes on all cores with TBB when found" ON)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)

# The library: one INTERFACE target that carries everything a user needs. Inside the
# tree it is CGAL::Cylindrical_parameterization (an alias), and installed it has the
# same name (EXPORT_NAME), so programs in and out of the tree are written alike.
add_library(CGAL_Cylindrical_parameterization INTERFACE)
add_library(CGAL::Cylindrical_parameterization ALIAS CGAL_Cylindrical_parameterization)
set_target_properties(CGAL_Cylindrical_parameterization PROPERTIES EXPORT_NAME Cylindrical_parameterization)
target_include_directories(CGAL_Cylindrical_parameterization INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(CGAL_Cylindrical_parameterization INTERFACE cxx_std_17)
# libpng: the PNG pictures of the IO headers (the geometry image itself needs no image library).
find_package(PNG REQUIRED)
# (The export names CGAL::CGAL by its target, CGAL, which the package config's
# find_dependency(CGAL) defines.)
target_link_libraries(CGAL_Cylindrical_parameterization INTERFACE CGAL::CGAL Eigen3::Eigen PNG::PNG)
# CGAL's own planar parameterizers (mean value, ARAP: the cut-and-glue baseline) compile
# their default Eigen solvers only with CGAL's Eigen switch, as CGAL::Eigen3_support sets it.
target_compile_definitions(CGAL_Cylindrical_parameterization INTERFACE CGAL_EIGEN3_ENABLED)

# CHOLMOD (supernodal Cholesky) makes the linear solves of large meshes several times
# faster than Eigen's own SimplicialLDLT, which remains the fallback. When found, the
# library target carries it (and its switch), installed too: see cmake/FindCHOLMOD.cmake.
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
set(CYLINDRICAL_HAVE_CHOLMOD FALSE)
if(CYLINDRICAL_USE_CHOLMOD)
  find_package(CHOLMOD)
  if(CHOLMOD_FOUND)
    target_link_libraries(CGAL_Cylindrical_parameterization INTERFACE SuiteSparse::CHOLMOD)
    target_compile_definitions(CGAL_Cylindrical_parameterization INTERFACE CGAL_CYLINDRICAL_USE_CHOLMOD)
    set(CYLINDRICAL_HAVE_CHOLMOD TRUE)
    message(STATUS "Sparse Cholesky: CHOLMOD (${CHOLMOD_LIBRARY})")
  endif()
endif()
if(NOT CYLINDRICAL_HAVE_CHOLMOD)
  message(STATUS "Sparse Cholesky: Eigen SimplicialLDLT (CHOLMOD not found)")
endif()

# TBB (Debian's libtbb-dev): the passes of the progressive method over all vertices run
# on all cores, the vertices of one colour in parallel. CGAL's convention: the library
# target links TBB::tbb and defines CGAL_LINKED_WITH_TBB. Without it the passes run on
# one thread, with the same result.
set(CYLINDRICAL_HAVE_TBB FALSE)
if(CYLINDRICAL_USE_TBB)
  find_package(TBB CONFIG QUIET)
  if(TBB_FOUND)
    target_link_libraries(CGAL_Cylindrical_parameterization INTERFACE TBB::tbb)
    target_compile_definitions(CGAL_Cylindrical_parameterization INTERFACE CGAL_LINKED_WITH_TBB)
    set(CYLINDRICAL_HAVE_TBB TRUE)
    message(STATUS "Parallel passes: TBB ${TBB_VERSION}")
  endif()
endif()
if(NOT CYLINDRICAL_HAVE_TBB)
  message(STATUS "Parallel passes: off (CYLINDRICAL_USE_TBB is OFF, or TBB not found; Debian: libtbb-dev)")
endif()

# OpenImageIO: only IO/Geometry_image_EXR.h (OpenEXR) and the tests, which read the
# written images back with it. Kept out of the programs: its hundreds of shared
# libraries take longer to load than a 50k-face map takes to compute. Debian's CMake
# config of OpenImageIO 2.4 names the command-line tools of another package and fails
# without them: pkg-config comes first.
add_library(cylindrical_image_io INTERFACE)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CYLINDRICAL_OIIO QUIET IMPORTED_TARGET OpenImageIO)
endif()
if(CYLINDRICAL_OIIO_FOUND)
  target_link_libraries(cylindrical_image_io INTERFACE PkgConfig::CYLINDRICAL_OIIO)
  message(STATUS "OpenEXR files and image tests: OpenImageIO ${CYLINDRICAL_OIIO_VERSION} (pkg-config)")
else()
  find_package(OpenImageIO CONFIG QUIET)
  if(NOT OpenImageIO_FOUND)
    message(FATAL_ERROR "OpenImageIO not found (Debian: libopenimageio-dev); run cmake/install_dependencies.sh")
  endif()
  target_link_libraries(cylindrical_image_io INTERFACE OpenImageIO::OpenImageIO)
  message(STATUS "OpenEXR files and image tests: OpenImageIO ${OpenImageIO_VERSION} (CMake config)")
endif()

# VTK: only IO/VTK_tubular_mesh.h (.vtp and .vtk files with their point data) and what
# includes it. Only the modules it uses are linked, to keep the programs' start-up short.
set(CYLINDRICAL_HAVE_VTK FALSE)
add_library(cylindrical_vtk INTERFACE)
if(CYLINDRICAL_USE_VTK)
  find_package(VTK QUIET COMPONENTS IOXML IOLegacy CommonDataModel CommonCore CommonExecutionModel)
  if(VTK_FOUND)
    target_link_libraries(cylindrical_vtk INTERFACE VTK::IOXML VTK::IOLegacy VTK::CommonDataModel
                                                    VTK::CommonCore VTK::CommonExecutionModel)
    target_compile_definitions(cylindrical_vtk INTERFACE CGAL_CYLINDRICAL_HAVE_VTK)
    set(CYLINDRICAL_HAVE_VTK TRUE)
    message(STATUS "VTK files (.vtp, .vtk): VTK ${VTK_VERSION}")
  endif()
endif()
if(NOT CYLINDRICAL_HAVE_VTK)
  message(STATUS "VTK files (.vtp, .vtk): off (CYLINDRICAL_USE_VTK is OFF, or VTK not found; Debian: libvtk9-dev, "
                 "which cmake/install_dependencies.sh installs)")
endif()

# Everything the project's own programs link: the library as a user gets it.
add_library(cylindrical_programs INTERFACE)
target_link_libraries(cylindrical_programs INTERFACE CGAL::Cylindrical_parameterization)

if(CYLINDRICAL_BUILD_TOOLS OR CYLINDRICAL_BUILD_TESTS OR CYLINDRICAL_BUILD_BENCHMARKS)
  add_subdirectory(tools) # the tests and benchmarks run the tool
endif()
# before the examples: their add_test() registers nothing in a folder added earlier
if(CYLINDRICAL_BUILD_TESTS OR CYLINDRICAL_BUILD_EXAMPLES)
  enable_testing()
endif()
if(CYLINDRICAL_BUILD_EXAMPLES)
  add_subdirectory(examples/Cylindrical_parameterization)
endif()
# after tools/ (the Python tests run the tool), before the consumer tests (which import
# the installed module)
if(CYLINDRICAL_BUILD_PYTHON)
  add_subdirectory(python)
else()
  message(STATUS "Python module: off (CYLINDRICAL_BUILD_PYTHON is OFF)")
endif()
if(CYLINDRICAL_BUILD_TESTS)
  add_subdirectory(test/Cylindrical_parameterization)
  add_subdirectory(test/fuzz)
  include(test/consumer_tests.cmake)
endif()
if(CYLINDRICAL_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
add_subdirectory(doc)

# Install: the headers and a CMake package, so a program outside the tree writes
#   find_package(CGAL_Cylindrical_parameterization REQUIRED)
#   target_link_libraries(my_program PRIVATE CGAL::Cylindrical_parameterization)
# The package config finds CGAL, Eigen, libpng and (if this build used it) CHOLMOD.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(CYLINDRICAL_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Cylindrical_parameterization)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_Cylindrical_parameterization EXPORT CGAL_Cylindrical_parameterizationTargets)
install(EXPORT CGAL_Cylindrical_parameterizationTargets NAMESPACE CGAL:: DESTINATION ${CYLINDRICAL_CONFIG_DIR})
configure_package_config_file(cmake/CGAL_Cylindrical_parameterizationConfig.cmake.in
  ${CMAKE_BINARY_DIR}/CGAL_Cylindrical_parameterizationConfig.cmake
  INSTALL_DESTINATION ${CYLINDRICAL_CONFIG_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/CGAL_Cylindrical_parameterizationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_BINARY_DIR}/CGAL_Cylindrical_parameterizationConfig.cmake
              ${CMAKE_BINARY_DIR}/CGAL_Cylindrical_parameterizationConfigVersion.cmake
              cmake/FindCHOLMOD.cmake
        DESTINATION ${CYLINDRICAL_CONFIG_DIR})

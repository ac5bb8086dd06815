/// \defgroup PkgCylindricalParameterizationRef Reference manual
/// The classes and functions of the package, by topic.

/// \defgroup PkgCylindricalParameterizationMethods Parameterization methods
/// \ingroup PkgCylindricalParameterizationRef
/// The parameterizers: the progressive stretch-minimizing method, the linear map, and
/// the planar cut-and-glue baseline.

/// \defgroup PkgCylindricalParameterizationDomain The cylinder domain
/// \ingroup PkgCylindricalParameterizationRef
/// Periodic offsets (turns), lifting and wrapping.

/// \defgroup PkgCylindricalParameterizationInput Input checks and repair
/// \ingroup PkgCylindricalParameterizationRef
/// What makes a mesh a tube, and why a mesh is not one.

/// \defgroup PkgCylindricalParameterizationChecks Checker, measures and reports
/// \ingroup PkgCylindricalParameterizationRef
/// Validity of a map onto the cylinder and its distortion.

/// \defgroup PkgCylindricalParameterizationSampling Sampling
/// \ingroup PkgCylindricalParameterizationRef
/// Point location in the domain, geometry images, normal maps and remeshing.

/// \defgroup PkgCylindricalParameterizationIO Files
/// \ingroup PkgCylindricalParameterizationRef
/// Reading tubes; writing maps, images, textures and pictures.

/// \defgroup PkgCylindricalParameterizationGenerators Test surfaces
/// \ingroup PkgCylindricalParameterizationRef
/// Analytic tubes at any resolution, for tests, examples and benchmarks.

/// \defgroup PkgCylindricalParameterizationEnums Error codes and enumerations
/// \ingroup PkgCylindricalParameterizationRef
/// The package's additions to CGAL's `Error_code`, and its enumerations.

/// \defgroup PkgCylindricalParameterizationNamedParameters Named parameters
/// \ingroup PkgCylindricalParameterizationRef
/// The package's named parameters and how to combine them with CGAL's.

/// \namespace CGAL
/// The CGAL namespace.

/// \namespace CGAL::Surface_mesh_parameterization
/// CGAL's parameterization namespace, which this package extends.

/// \namespace CGAL::Surface_mesh_parameterization::IO
/// Files of the package.

/// \namespace CGAL::Surface_mesh_parameterization::parameters
/// Starters of the package's named parameters.

// The distortion measures by the names the tool's --stats-json and the Python module's
// report use, in one place so that the two cannot drift apart.
#ifndef CYLINDRICAL_PARAMETERIZATION_DISTORTION_FIELDS_H
#define CYLINDRICAL_PARAMETERIZATION_DISTORTION_FIELDS_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>

#include <utility>
#include <vector>

/// `visit(name, value)` for each measure, in the order of --stats-json.
template <class Visit>
void for_each_distortion_field(const CGAL::Surface_mesh_parameterization::Cylindrical_distortion& d, Visit&& visit)
{
  visit("flipped_faces", d.flipped_faces);
  visit("symmetric_stretch", d.symmetric_stretch);
  visit("l2_stretch", d.l2_stretch);
  visit("linf_stretch", d.linf_stretch);
  visit("inverse_l2_stretch", d.inverse_l2_stretch);
  visit("area_distortion", d.area_distortion);
  visit("area_distortion_95", d.area_distortion_95);
  visit("angle_distortion", d.angle_distortion);
}

#endif // CYLINDRICAL_PARAMETERIZATION_DISTORTION_FIELDS_H

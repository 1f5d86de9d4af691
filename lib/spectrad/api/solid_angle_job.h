#pragma once
// spectrad radiometry solid-angle (Python: radiometry_solid_angle): the solid angle [sr] of a
// cone, triangle, rectangle, disk or sphere seen from a point, by its closed form
// (radiometry/solid_angle.h), with an optional numerical check by stratified sampling of a
// cone of directions that contains the shape (a check that resolves small solid angles).
#include <optional>
#include <string>
#include <vector>

#include "spectrad/api/job.h"

namespace spectrad::api {

struct SolidAngleRequest {
  // Exactly one shape:
  std::optional<double> cone_half_angle_deg;     ///< a cone about +z from the point [deg], (0, 180]
  std::optional<std::vector<double>> triangle;   ///< x1,y1,z1, x2,y2,z2, x3,y3,z3
  std::optional<std::vector<double>> rectangle;  ///< corner x,y,z, edge1 x,y,z, edge2 x,y,z
  std::optional<std::vector<double>> disk;       ///< centre x,y,z, normal x,y,z, radius (> 0)
  std::optional<std::vector<double>> sphere;     ///< centre x,y,z, radius (> 0)
  std::vector<double> point = {0.0, 0.0, 0.0};   ///< the viewpoint x,y,z
  bool check = false;                            ///< also estimate numerically
  double grid = 400;                             ///< the check's n (an n x 2n grid per replica), 4..20000
};

struct SolidAngleReport {
  std::string shape;
  Vec3 point;
  double solid_angle_sr = 0.0;
  // The check:
  std::optional<double> numeric_sr, numeric_error;
  long numeric_evaluations = 0;
  int grid = 0;
  double sampled_half_angle_deg = 0.0;  ///< the half-angle of the cone of directions sampled
  Vec3 sampled_axis;
};

SolidAngleReport solid_angle(const SolidAngleRequest& r);
Report to_json(const SolidAngleReport& r);

}  // namespace spectrad::api

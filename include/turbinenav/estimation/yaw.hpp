// Relative yaw from the hub-tower gap (the paper's eq. 4), signed as DESIGN.md
// says: > 0 means the UAV must move to its right to reach the rotor axis.
//
// The rotor centre stands hub_offset in front of the tower's axis; seen at a
// relative yaw psi it shows delta = f sin(psi) hub_offset / ((d - hub_offset
// cos psi) cos^2 phi) pixels beside the axis (it is nearer than the tower by
// hub_offset cos psi). Solved for psi by a few fixed-point steps from eq. 4.
#pragma once

#include <cmath>

#include <opencv2/core/types.hpp>

#include "turbinenav/estimation/tower_edges.hpp"
#include "turbinenav/estimation/turbine_model.hpp"
#include "turbinenav/scene/camera.hpp"

namespace turbinenav {

struct YawEstimate {
  double yaw_deg = NAN;
  double sigma_deg = NAN;
  double delta_px = NAN;          // hub x minus the tower axis at the hub's row
  const char* reason = "no-hub";  // "ok", "no-hub", "no-tower-axis", "no-distance", "out-of-domain"
  bool ok() const { return std::isfinite(yaw_deg); }
};

YawEstimate relative_yaw(cv::Point2f hub, double hub_sigma_px, const TowerEdges& edges,
                         double distance_m, double distance_sigma_m, const Intrinsics& camera,
                         const TurbineModel& turbine);

}  // namespace turbinenav

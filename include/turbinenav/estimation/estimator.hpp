// Steps 6-8 of DESIGN.md for one frame: from a detection to distance, relative
// yaw and blade orientation, each with its uncertainty or the reason it is
// unknown.
#pragma once

#include <opencv2/core.hpp>

#include "turbinenav/estimation/range.hpp"
#include "turbinenav/estimation/tower_edges.hpp"
#include "turbinenav/estimation/turbine_model.hpp"
#include "turbinenav/estimation/yaw.hpp"
#include "turbinenav/scene/camera.hpp"
#include "turbinenav/vision/detector.hpp"

namespace turbinenav {

struct FrameEstimate {
  TowerEdges tower_edges;
  RangeEstimate range;
  YawEstimate yaw;
  double blades_deg[3] = {NAN, NAN, NAN};  // image, from up, clockwise, ascending
  int blade_count = 0;
  // The blade nearest the tower's upward direction, clockwise from it, in [0, 120).
  double rotor_phase_deg = NAN;
};

struct EstimatorParams {
  TowerEdgeParams tower_edges;
  double hub_sigma_axes_px = 0.7;       // hub uncertainty when blade axes fixed it ...
  double hub_sigma_lines_widths = 0.3;  // ... and when only the lines did, in tower widths
};

// Roll and pitch: the camera's attitude, degrees (right side down, up positive).
FrameEstimate estimate_frame(const Detection& detection, const cv::Mat& smoothed, double roll_deg,
                             double pitch_deg, const Intrinsics& camera,
                             const TurbineModel& turbine, const EstimatorParams& params = {});

}  // namespace turbinenav

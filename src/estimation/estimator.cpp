#include "turbinenav/estimation/estimator.hpp"

#include <algorithm>
#include <cmath>

namespace turbinenav {

namespace {

void blade_orientation(const Detection& d, double roll_deg, FrameEstimate& e) {
  e.blade_count = 0;
  // The blade axes are the sharper measure of direction; the groups serve otherwise.
  if (d.axes.size() >= d.blades.size()) {
    for (const BladeAxis& a : d.axes)
      if (e.blade_count < 3)
        e.blades_deg[e.blade_count++] =
            wrap_deg(rad2deg(std::atan2(a.direction.x, -a.direction.y)));
  } else {
    for (const Blade& b : d.blades)
      if (e.blade_count < 3) e.blades_deg[e.blade_count++] = b.angle_deg;
  }
  std::sort(e.blades_deg, e.blades_deg + e.blade_count);
  if (e.blade_count == 0) return;
  const double up = wrap_deg(-roll_deg);
  double phase = 360.0;
  for (int i = 0; i < e.blade_count; ++i)
    phase = std::min(phase, std::fmod(wrap_deg(e.blades_deg[i] - up), 120.0));
  e.rotor_phase_deg = phase;
}

}  // namespace

FrameEstimate estimate_frame(const Detection& d, const cv::Mat& smoothed, double roll_deg,
                             double pitch_deg, const Intrinsics& camera,
                             const TurbineModel& turbine, const EstimatorParams& params) {
  FrameEstimate e;
  const Tower* tower = d.tower();
  if (!tower) return e;
  fit_tower_edges(smoothed, *tower, params.tower_edges, e.tower_edges);
  e.range = range_from_tower(e.tower_edges, tower->top.y, pitch_deg, camera, turbine);
  if (d.found) {
    const double hub_sigma =
        d.axes.size() >= 2 ? params.hub_sigma_axes_px : params.hub_sigma_lines_widths * d.scale_px;
    e.yaw = relative_yaw(d.hub, hub_sigma, e.tower_edges, e.range.distance_m, e.range.sigma_m,
                         camera, turbine);
    blade_orientation(d, roll_deg, e);
  }
  return e;
}

}  // namespace turbinenav

#include "turbinenav/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "turbinenav/scene/renderer.hpp"
#include "turbinenav/scene/scenario.hpp"

namespace turbinenav {

LoopResult run_closed_loop(const SceneSpec& scene, const TurbineModel& model,
                           const LoopStart& start, const LoopParams& params, std::uint64_t seed,
                           std::vector<LoopSample>* log) {
  SceneSpec spec = scene;
  const Pose first = pose_facing_hub(spec.turbine, start.distance_m, start.yaw_deg, start.height_m,
                                     start.heading_offset_deg, 0.0, 0.0);
  Vehicle vehicle(params.vehicle, first.position, first.heading_deg, seed);
  SceneRenderer renderer;
  NavigatorParams nav_params = params.navigator;
  nav_params.turbine = model;
  Navigator navigator(nav_params);
  cv::Mat bgr, grey;
  GroundTruth truth;
  LoopResult result;
  const double dt = 1.0 / params.frame_rate_hz;
  const int substeps = 5;
  double arrived_since = -1.0;

  for (double t = 0.0; t <= params.max_time_s; t += dt) {
    spec.pose = vehicle.camera_pose();
    spec.seed = seed * 100003 + static_cast<std::uint64_t>(result.frames);
    renderer.render(spec, bgr, &truth);
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    const NavFrame& f =
        navigator.process(grey, t, spec.pose.roll_deg, spec.pose.pitch_deg, spec.intrinsics);
    const Command cmd = f.command;
    vehicle.command(t, cmd);

    ++result.frames;
    result.detections += f.detected ? 1 : 0;
    result.min_blade_clearance_m =
        std::min(result.min_blade_clearance_m, blade_clearance(spec.turbine, vehicle.position()));
    if (log)
      log->push_back({t, vehicle.position(), vehicle.heading_deg(), f.task, f.detected, f.fresh,
                      f.distance_m, truth.distance_tower_m, f.yaw_deg, truth.yaw_deg, cmd});
    result.time_s = t;
    result.final_task = f.task;
    result.final_distance_m = truth.distance_tower_m;
    result.final_yaw_deg = truth.yaw_deg;
    if (f.task == Task::kArrived) {
      if (arrived_since < 0.0) arrived_since = t;
      if (t - arrived_since >= params.arrive_hold_s) {
        result.arrived = true;
        break;
      }
    } else {
      arrived_since = -1.0;
    }
    for (int s = 1; s <= substeps; ++s)
      vehicle.step(t + dt * s / substeps, dt / substeps);
  }
  return result;
}

}  // namespace turbinenav

#include "turbinenav/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "turbinenav/estimation/estimator.hpp"
#include "turbinenav/scene/renderer.hpp"
#include "turbinenav/scene/scenario.hpp"
#include "turbinenav/vision/detector.hpp"

namespace turbinenav {

namespace {

double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + ab * t)).norm();
}

// Closest distance from `p` to the blades (rotor centre to tip, each).
double blade_clearance(const TurbineSpec& t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = t.rotor_centre();
  double best = 1e9;
  for (int k = 0; k < 3; ++k)
    best = std::min(best, segment_distance(p, c, c + t.blade_direction(k) * t.blade_length));
  return best;
}

}  // namespace

LoopResult run_closed_loop(const SceneSpec& scene, const TurbineModel& model,
                           const LoopStart& start, const LoopParams& params, std::uint64_t seed,
                           std::vector<LoopSample>* log) {
  SceneSpec spec = scene;
  const Pose first = pose_facing_hub(spec.turbine, start.distance_m, start.yaw_deg, start.height_m,
                                     start.heading_offset_deg, 0.0, 0.0);
  Vehicle vehicle(params.vehicle, first.position, first.heading_deg, seed);
  SceneRenderer renderer;
  Detector detector;
  HubTracker tracker(params.tracker);
  ScalarFilter distance(params.distance_filter), yaw(params.yaw_filter);
  Guidance guidance(params.guidance);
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
    const Detection& d = detector.detect(grey, spec.pose.roll_deg);
    const FrameEstimate e =
        estimate_frame(d, detector.edge_detector().smoothed(), spec.pose.roll_deg,
                       spec.pose.pitch_deg, spec.intrinsics, model);
    const double hub_sigma = d.axes.size() >= 2 ? 1.0 : std::max(1.0, 0.3 * d.scale_px);
    tracker.update(t, d.found, Eigen::Vector2d(d.hub.x, d.hub.y), hub_sigma);
    // Only a detection the track accepted feeds the estimates' filters.
    const bool fresh = tracker.measured();
    distance.update(t, fresh ? e.range.distance_m : NAN, e.range.sigma_m);
    yaw.update(t, fresh ? e.yaw.yaw_deg : NAN, std::max(0.5, e.yaw.sigma_deg));

    GuidanceInput in;
    in.track_valid = tracker.valid();
    in.fresh = fresh;
    in.hub_x = tracker.position().x();
    in.hub_y = tracker.position().y();
    in.distance_m = distance.value();
    in.yaw_deg = yaw.value();
    in.width = spec.intrinsics.width;
    in.height = spec.intrinsics.height;
    in.focal_px = spec.intrinsics.fx;
    const Command cmd = guidance.step(in);
    vehicle.command(t, cmd);

    ++result.frames;
    result.detections += d.found ? 1 : 0;
    result.min_blade_clearance_m =
        std::min(result.min_blade_clearance_m, blade_clearance(spec.turbine, vehicle.position()));
    if (log)
      log->push_back({t, vehicle.position(), vehicle.heading_deg(), guidance.task(), d.found, fresh,
                      in.distance_m, truth.distance_tower_m, in.yaw_deg, truth.yaw_deg, cmd});
    result.time_s = t;
    result.final_task = guidance.task();
    result.final_distance_m = truth.distance_tower_m;
    result.final_yaw_deg = truth.yaw_deg;
    if (guidance.task() == Task::kArrived) {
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

// One closed-loop flight in simulation, its log as CSV for plot_flight.py.
//
//   turbinenav-fly [--distance M] [--yaw DEG] [--camera DEG] [--phase DEG] [--seed N] [--log FILE]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "turbinenav/sim/closed_loop.hpp"

using namespace turbinenav;

int main(int argc, char** argv) {
  LoopStart start;
  double phase = 20.0;
  unsigned long long seed = 1;
  std::string log_path = "out/fly/log.csv";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    const char* v = argv[i + 1];
    if (a == "--distance")
      start.distance_m = std::atof(v);
    else if (a == "--yaw")
      start.yaw_deg = std::atof(v);
    else if (a == "--camera")
      start.heading_offset_deg = std::atof(v);
    else if (a == "--phase")
      phase = std::atof(v);
    else if (a == "--seed")
      seed = std::strtoull(v, nullptr, 10);
    else if (a == "--log")
      log_path = v;
    else {
      std::fprintf(stderr,
                   "usage: %s [--distance M] [--yaw DEG] [--camera DEG] [--phase DEG] [--seed N] "
                   "[--log FILE]\n",
                   argv[0]);
      return 2;
    }
  }
  SceneSpec scene;
  scene.intrinsics = Intrinsics::from_hfov(480, 270, 60.0);
  scene.turbine.rotor_phase_deg = phase;
  const TurbineModel model = scene.turbine.data_sheet();
  const LoopParams params;
  std::vector<LoopSample> log;
  const LoopResult r = run_closed_loop(scene, model, start, params, seed, &log);

  const std::filesystem::path path(log_path);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  FILE* f = std::fopen(log_path.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", log_path.c_str());
    return 1;
  }
  const Eigen::Vector3d c = scene.turbine.rotor_centre();
  const Eigen::Vector3d axis = scene.turbine.rotor_axis();
  // The turbine's place, for the plot: tower, rotor centre, rotor axis.
  std::fprintf(f,
               "# tower_x=%.3f tower_y=%.3f rotor_x=%.3f rotor_y=%.3f axis_x=%.4f axis_y=%.4f "
               "desired=%.2f\n",
               scene.turbine.base.x(), scene.turbine.base.y(), c.x(), c.y(), axis.x(), axis.y(),
               params.navigator.guidance.desired_distance_m);
  std::fprintf(f,
               "time_s,x,y,z,heading_deg,task,detected,fresh,distance_m,true_distance_m,yaw_deg,"
               "true_yaw_deg,"
               "forward,right,down,yaw_rate\n");
  for (const LoopSample& s : log) {
    std::fprintf(f, "%.2f,%.3f,%.3f,%.3f,%.2f,%s,%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n",
                 s.time_s, s.position.x(), s.position.y(), s.position.z(), s.heading_deg,
                 to_string(s.task), s.detected, s.fresh, s.distance_m, s.true_distance_m, s.yaw_deg,
                 s.true_yaw_deg, s.command.forward, s.command.right, s.command.down,
                 s.command.yaw_rate);
  }
  std::fclose(f);
  std::printf(
      "%s after %.1f s: %.1f m from the tower, %+.1f deg off the axis, task %s; log in %s\n",
      r.arrived ? "arrived" : "not arrived", r.time_s, r.final_distance_m, r.final_yaw_deg,
      to_string(r.final_task), log_path.c_str());
  return r.arrived ? 0 : 1;
}

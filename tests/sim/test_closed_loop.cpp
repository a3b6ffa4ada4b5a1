// The loop closed in simulation from seeded random starts: 40-80 m from the
// tower, up to 60 degrees off the rotor axis, the camera turned up to 45
// degrees away (the turbine sometimes out of the first view), gusts and
// sensor noise. Prints the success rate, times and clearances; asserts the
// safety properties on every run.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "rendered.hpp"
#include "turbinenav/sim/closed_loop.hpp"

using namespace turbinenav;

namespace {

struct Flight {
  LoopFlight flight;
  LoopResult result;
  bool moved_without_fresh_vision = false;
};

}  // namespace

TEST(ClosedLoop, RandomStartsReachTheInspectionPointSafely) {
  // Issue 3's 50 starts (4 minutes here); TURBINENAV_CLOSED_LOOP_RUNS sets fewer. The first
  // starts are the same whatever the count. TURBINENAV_CLOSED_LOOP_FIRST
  // skips to a later start: the sanitizers' run, 5x slower, flies one short flight that still
  // searches, centres, aligns and approaches (start 15: the camera 39 deg off, 30 s). Starts
  // from 50 on are not issue 3's: FIRST=50 flies 50 others (README: what they show).
  const char* runs_env = std::getenv("TURBINENAV_CLOSED_LOOP_RUNS");
  const char* first_env = std::getenv("TURBINENAV_CLOSED_LOOP_FIRST");
  const int kRuns = runs_env ? std::clamp(std::atoi(runs_env), 1, 50) : 50;
  const int first = first_env ? std::clamp(std::atoi(first_env), 0, 100000) : 0;
  const LoopParams params;
  const double clearance_margin = 5.0;  // m from any blade
  std::vector<Flight> runs(kRuns);
  const std::vector<LoopFlight> flights = random_loop_flights(first + kRuns);
  for (int i = 0; i < kRuns; ++i)
    runs[i].flight = flights[first + i];
  // Two workers, the machine's two cores, each taking the next start when it is free: a failed
  // start flies the whole time limit, five times an arrival's.
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i = next++; i < kRuns; i = next++) {
      std::vector<LoopSample> log;
      const LoopFlight& f = runs[i].flight;
      runs[i].result =
          run_closed_loop(f.scene, f.scene.turbine.data_sheet(), f.start, params, f.seed, &log);
      for (const LoopSample& s : log)
        if (s.command.translates() && !s.fresh) runs[i].moved_without_fresh_vision = true;
    }
  };
  std::thread a(work), b(work);
  a.join();
  b.join();

  int arrived = 0;
  std::vector<double> times;
  double min_clearance = 1e9;
  for (int i = 0; i < kRuns; ++i) {
    const Flight& r = runs[i];
    const int start = first + i;
    const bool ok =
        r.result.arrived &&
        std::abs(r.result.final_distance_m - params.navigator.guidance.desired_distance_m) <= 1.5 &&
        std::abs(r.result.final_yaw_deg) <= params.navigator.guidance.yaw_tolerance_deg + 2.0;
    arrived += ok;
    if (ok) times.push_back(r.result.time_s);
    min_clearance = std::min(min_clearance, r.result.min_blade_clearance_m);
    std::printf(
        "run %2d: start %4.1f m %+5.1f deg, camera %+5.1f deg off | %s after %5.1f s: %5.1f m "
        "%+5.1f deg "
        "(%s), clearance %4.1f m, detected %d/%d frames\n",
        start, r.flight.start.distance_m, r.flight.start.yaw_deg, r.flight.start.heading_offset_deg,
        ok ? "ARRIVED" : "failed ", r.result.time_s, r.result.final_distance_m,
        r.result.final_yaw_deg, to_string(r.result.final_task), r.result.min_blade_clearance_m,
        r.result.detections, r.result.frames);
    EXPECT_FALSE(r.moved_without_fresh_vision) << "run " << start;
    EXPECT_GT(r.result.min_blade_clearance_m, clearance_margin) << "run " << start;
  }
  std::sort(times.begin(), times.end());
  std::printf(
      "closed loop: %d of %d runs arrived (issue 3 wants 95 %%); median time %.1f s; minimum blade "
      "clearance %.1f m\n",
      arrived, kRuns, times.empty() ? NAN : times[times.size() / 2], min_clearance);
  // Issue 3's bar, 95 % of the 50 (50 arrive since session 34's blades in colour, 48 in session
  // 33). A shortened run (the sanitizers') or other starts check the safety of their flights only.
  if (first == 0 && kRuns == 50) {
    EXPECT_GE(arrived, 48);
  }
}

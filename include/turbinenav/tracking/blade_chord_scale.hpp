// The blades' chord as a second range cue, learned from the first. A blade's apparent chord
// near the hub is f c / (d - dp), the rotor dp (the hub's offset) nearer than the tower's
// axis, c an effective chord in metres that no data sheet gives (it depends on the blade's
// profile, its pitch and the view of it), but that stays put while the UAV approaches a
// parked rotor from near its axis. While the tower's two edges measure the range, each
// blade's c is learned from them; where the tower shows one edge only (a blade pointing down
// hides the other, a shaded limb against like ground), the chords give the range.
#pragma once

#include <array>
#include <vector>

#include "turbinenav/estimation/range.hpp"
#include "turbinenav/tracking/scalar_filter.hpp"
#include "turbinenav/vision/blade_axis.hpp"

namespace turbinenav {

struct BladeChordScaleParams {
  // A blade's learned chord wanders slowly as the view changes.
  ScalarFilterParams filter{0.01, 3.0, 6, 120.0};
  double same_blade_deg = 15.0;    // an axis this close in direction is the blade learned
  int min_learned = 10;            // tower ranges a blade learned from before it is read
  double max_sigma_frac = 0.02;    // its learned chord's sigma, of itself, before it is read
  double model_sigma_frac = 0.04;  // what a reading adds: the chord drifts with the view
  int min_blades = 2;              // learned blades read in the frame, their ranges agreeing
  // The blades' ranges must agree within this many of their sigmas, and a tower's range
  // farther from theirs (by its sigma and theirs) is not taken.
  double agree_sigmas = 3.0;
  double max_scale_mismatch = 0.2;  // the detection's tower width from the range given
};

class BladeChordScale {
 public:
  explicit BladeChordScale(const BladeChordScaleParams& params = {}) : params_(params) {}
  void set_params(const BladeChordScaleParams& params);
  void reset() { blades_.fill(Blade{}); }

  // This frame's range, from the tower's (`tower`, maybe none) and the solid blade axes'
  // chords: the tower's where the chords cannot say or agree (each solid axis's chord is then
  // learned from it); the chords' where the tower gives none, or one far from theirs (one
  // wrong pair of edges: a shading line and a limb, a blade's edge). `tower_width_px`: the
  // width the detection placed the axes' stations by, which must fit the chords' range; where
  // it does not and the tower's range is far from the chords', neither is taken (reason
  // "tower-chords-disagree").
  RangeEstimate update(double time_s, const RangeEstimate& tower,
                       const std::vector<BladeAxis>& axes, double tower_width_px, double focal_px,
                       const TurbineModel& turbine);
  // Learns each solid axis's chord from a range the tower measured in the same frame.
  void learn(double time_s, const std::vector<BladeAxis>& axes, double focal_px,
             const RangeEstimate& range, const TurbineModel& turbine);
  // The range the solid axes' chords give (reason "blade-chord"), or none: "chord-unlearned"
  // with fewer than min_blades learned among them, "chords-disagree".
  RangeEstimate range(const std::vector<BladeAxis>& axes, double focal_px,
                      const TurbineModel& turbine) const;
  // The chord learned for the blade pointing `angle_deg` (from up, clockwise); NaN if none.
  double chord_m(double angle_deg) const;

 private:
  struct Blade {
    double angle_deg = NAN;
    ScalarFilter chord{ScalarFilterParams{}};
    int learned = 0;
  };
  int find(double angle_deg) const;  // index of the blade learned there, -1 if none
  bool readable(const Blade& b) const;

  BladeChordScaleParams params_;
  std::array<Blade, 3> blades_;
};

}  // namespace turbinenav

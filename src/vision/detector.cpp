#include "turbinenav/vision/detector.hpp"

#include <algorithm>
#include <cmath>

namespace turbinenav {

const char* to_string(DetectFailure failure) {
  switch (failure) {
    case DetectFailure::kNone:
      return "none";
    case DetectFailure::kFrameTooSmall:
      return "frame-too-small";
    case DetectFailure::kNoLines:
      return "no-lines";
    case DetectFailure::kNoTower:
      return "no-tower";
    case DetectFailure::kTooFewBlades:
      return "too-few-blades";
    case DetectFailure::kBladesInconsistent:
      return "blades-inconsistent";
    case DetectFailure::kNoHub:
      return "no-hub";
  }
  return "?";
}

const Detection& Detector::detect(const cv::Mat& grey, double roll_deg) {
  Detection& r = result_;
  r.found = false;
  r.failure = DetectFailure::kNoLines;
  r.towers.clear();
  r.tower_index = -1;
  r.blades.clear();
  r.rejected_blades.clear();
  r.intersections = {};
  r.axes.clear();
  r.hub = r.hub_guess = cv::Point2f(NAN, NAN);
  r.scale_px = r.search_radius = NAN;
  if (grey.empty() || grey.rows < kMinFrameSide || grey.cols < kMinFrameSide) {
    r.lines.clear();
    r.failure = DetectFailure::kFrameTooSmall;
    return r;
  }

  r.thresholds = edge_detector_.detect(grey, params_.edges, edges_);
  line_detector_.detect(edges_, params_.lines, r.lines);
  if (r.lines.empty()) return r;

  const cv::Size size = grey.size();
  // Every tower edge is kept out of the blade search, whichever tower wins.
  find_towers(r.lines, edge_detector_.smoothed(), roll_deg, params_.tower, r.towers, excluded_);
  if (r.towers.empty()) {
    r.failure = DetectFailure::kNoTower;
    return r;
  }

  const int tries = std::min<int>(params_.max_tower_candidates, static_cast<int>(r.towers.size()));
  for (int i = 0; i < tries; ++i) {
    if (try_tower(i, size, roll_deg)) {
      r.found = true;
      r.failure = DetectFailure::kNone;
      break;
    }
  }
  return r;
}

bool Detector::try_tower(int index, cv::Size size, double roll_deg) {
  Detection& r = result_;
  Tower& tower = r.towers[index];
  r.tower_index = index;
  extend_tower_top(edges_, params_.tower_top_gap_px(size.height), tower);
  const float fallback = static_cast<float>(params_.fallback_width_frac * size.height);
  r.scale_px = tower.two_edges && tower.width_at_top_px > 1.f ? tower.width_at_top_px : fallback;
  r.hub_guess = tower.top;
  cv::Point2f converged;
  if (find_convergence(r.lines, excluded_, tower, r.scale_px, size.height, params_.convergence,
                       converged))
    r.hub_guess = converged;
  const BladeParams& bp = params_.blades;
  r.search_radius = std::clamp(static_cast<float>(bp.search_radius_widths) * r.scale_px,
                               static_cast<float>(bp.min_search_radius_frac * size.height),
                               static_cast<float>(bp.max_search_radius_frac * size.height));

  select_blade_segments(r.lines, excluded_, r.hub_guess, r.search_radius, selected_, directions_);
  group_blades(r.lines, selected_, directions_, bp.group_tolerance_deg, groups_);
  r.blades = groups_;
  vote_blades(r.blades, bp, r.rejected_blades);
  // Two blades pass the vote whatever their angle, and many false ones can
  // out-vote the true: then the most complete consistent rotor is taken.
  if (!is_rotor(r.blades, bp) && !best_rotor(groups_, bp, r.blades, r.rejected_blades)) {
    r.failure = groups_.size() < static_cast<size_t>(params_.min_blades)
                    ? DetectFailure::kTooFewBlades
                    : DetectFailure::kBladesInconsistent;
    return false;
  }
  if (static_cast<int>(r.blades.size()) < params_.min_blades) {
    r.failure = DetectFailure::kTooFewBlades;
    return false;
  }
  if (!locate_hub(r.lines, r.blades, tower, r.hub_guess, r.scale_px, params_.hub, r.intersections,
                  r.hub)) {
    r.failure = DetectFailure::kNoHub;
    return false;
  }
  if (params_.refine_with_axes) refine_with_axes(roll_deg);
  return true;
}

void Detector::refine_with_axes(double roll_deg) {
  Detection& r = result_;
  const cv::Point2d start(r.hub.x, r.hub.y);
  cv::Point2d hub = start;
  const double max_shift = params_.axes_max_shift_widths * r.scale_px;
  const double down = wrap_deg(180.0 - roll_deg);
  directions_.clear();
  for (const Blade& b : r.blades)
    directions_.push_back(b.angle_deg);
  if (r.blades.size() == 2) {
    // With two blades seen, the third is roughly opposite their bisector.
    const double a = r.blades[0].angle_deg, b = r.blades[1].angle_deg;
    const double bisector = wrap_deg(a + 0.5 * std::remainder(b - a, 360.0));
    directions_.push_back(wrap_deg(bisector + 180.0));
  }
  // Twice: the profiles are placed from the hub, so a better hub places them better.
  for (int round = 0; round < 2; ++round) {
    axes_.clear();
    for (double angle : directions_) {
      // In front of the tower a blade's edges are lost among the tower's own.
      if (angle_between_deg(angle, down) < params_.axes_tower_clearance_deg) continue;
      BladeAxis axis;
      if (fit_blade_axis(edge_detector_.smoothed(), hub, angle, r.scale_px, params_.axes, axis))
        axes_.push_back(axis);
    }
    cv::Point2d refined;
    if (!intersect_axes(axes_, refined)) return;
    if (std::hypot(refined.x - start.x, refined.y - start.y) > max_shift) return;
    hub = refined;
    r.hub = cv::Point2f(hub);
    r.axes = axes_;
  }
}

}  // namespace turbinenav

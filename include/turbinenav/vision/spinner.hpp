// The spinner: the round nose in front of the hub, whose outline is a circle about the rotor
// centre seen from anywhere near the rotor axis. Close up the blades' roots are as wide as the
// spinner and their edges, extended, cross well off it; the outline's centre does not depend on
// them.
#pragma once

#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

namespace turbinenav {

struct SpinnerParams {
  // Radii sought, in tower widths at the top: a spinner is about as wide as the tower's top.
  double min_radius_widths = 0.3;
  double max_radius_widths = 1.3;
  double min_radius_px = 5.0;        // smaller outlines are a few pixels of blur
  double max_radius_frac = 0.15;     // of the frame's height
  double search_widths = 2.0;        // centres this far from the hub estimate
  double min_edge_contrast = 2.5;    // grey levels per pixel on the outline
  double max_misalignment_deg = 20;  // between the outline's gradient and the radius
  int rays = 72;                     // the outline is sought on this many rays from the centre
  double min_support = 0.6;          // fraction of rays that find it, occluded by the blades or not
  double max_residual_px = 1.0;      // outline points farther from the fitted circle are dropped
};

struct Spinner {
  cv::Point2f centre{NAN, NAN};
  float radius_px = NAN;
  double support = 0.0;  // fraction of the rays whose outline point fits the circle
};

// Finds the spinner's outline about `hub` in `smoothed` (the pre-smoothed grey image, CV_8UC1,
// valid inside `window`); `scale_px` is the tower's width at its top. Buffers persist across
// calls.
class SpinnerFinder {
 public:
  bool find(const cv::Mat& smoothed, cv::Rect window, cv::Point2f hub, double scale_px,
            const SpinnerParams& params, Spinner& spinner);

 private:
  // Votes for centres over the square of `side` pixels from `origin` (frame pixels).
  void vote_centres(cv::Point origin, int side, const SpinnerParams& params);
  bool outline_about(cv::Point2d centre, const SpinnerParams& params, Spinner& spinner);

  double r_lo_ = 0.0, r_hi_ = 0.0;  // radii sought
  cv::Rect roi_;                    // of the frame, where the gradients are
  cv::Mat gx_, gy_, votes_;
  std::vector<double> peaks_;     // per ray and sample: the outline's radius where it peaks, or NaN
  std::vector<double> strength_;  // along one ray
  std::vector<int> agree_, seen_;
  std::vector<cv::Point2d> outline_, kept_;
};

}  // namespace turbinenav

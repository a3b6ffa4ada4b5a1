#include "turbinenav/vision/spinner.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "turbinenav/angles.hpp"

namespace turbinenav {

namespace {

float bilinear(const cv::Mat& m, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = m.ptr<float>(y0);
  const float* r1 = m.ptr<float>(y0 + 1);
  return (1.f - fy) * ((1.f - fx) * r0[x0] + fx * r0[x0 + 1]) +
         fy * ((1.f - fx) * r1[x0] + fx * r1[x0 + 1]);
}

// Least squares on x^2 + y^2 + D x + E y + F = 0 (Kasa): exact for points on a circle, and
// the outline's points span most of it.
bool fit_circle(const std::vector<cv::Point2d>& points, cv::Point2d& centre, double& radius) {
  if (points.size() < 5) return false;
  cv::Matx33d a = cv::Matx33d::zeros();
  cv::Vec3d b(0, 0, 0);
  for (const cv::Point2d& p : points) {
    const cv::Vec3d row(p.x, p.y, 1.0);
    const double z = -(p.x * p.x + p.y * p.y);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        a(i, j) += row[i] * row[j];
      b[i] += row[i] * z;
    }
  }
  cv::Vec3d s;
  if (!cv::solve(a, b, s, cv::DECOMP_CHOLESKY)) return false;
  centre = cv::Point2d(-0.5 * s[0], -0.5 * s[1]);
  const double r2 = centre.x * centre.x + centre.y * centre.y - s[2];
  if (!(r2 > 0.0)) return false;
  radius = std::sqrt(r2);
  return true;
}

}  // namespace

bool SpinnerFinder::find(const cv::Mat& smoothed, cv::Rect window, cv::Point2f hub, double scale_px,
                         const SpinnerParams& p, Spinner& spinner) {
  spinner = {};
  if (smoothed.empty() || !(scale_px > 0.0) || !std::isfinite(hub.x) || !std::isfinite(hub.y))
    return false;
  r_lo_ = std::max(p.min_radius_px, p.min_radius_widths * scale_px);
  r_hi_ = std::min(p.max_radius_widths * scale_px, p.max_radius_frac * smoothed.rows);
  if (!(r_hi_ >= r_lo_ + 1.0)) return false;
  const double reach = p.search_widths * scale_px;
  const int half = static_cast<int>(std::ceil(reach));
  const int margin = half + static_cast<int>(std::ceil(r_hi_)) + 2;
  const cv::Point c0(static_cast<int>(std::lround(hub.x)), static_cast<int>(std::lround(hub.y)));
  roi_ = cv::Rect(c0.x - margin, c0.y - margin, 2 * margin + 1, 2 * margin + 1) & window &
         cv::Rect(0, 0, smoothed.cols, smoothed.rows);
  if (roi_.width < 8 || roi_.height < 8) return false;
  const int border = cv::BORDER_REPLICATE | cv::BORDER_ISOLATED;
  cv::Sobel(smoothed(roi_), gx_, CV_32F, 1, 0, 3, 1.0 / 8.0, 0.0, border);
  cv::Sobel(smoothed(roi_), gy_, CV_32F, 0, 1, 3, 1.0 / 8.0, 0.0, border);

  vote_centres(cv::Point(c0.x - half, c0.y - half), 2 * half + 1, p);
  // The strongest peak of the votes may be a few shading bands inside the outline, or blade
  // edges meeting: the outline is judged about each of the best few.
  constexpr int kCandidates = 4;
  const float separation = static_cast<float>(0.5 * r_lo_);
  cv::Point2d candidates[kCandidates];
  int n = 0;
  for (; n < kCandidates; ++n) {
    double value = 0.0;
    cv::Point peak;
    cv::minMaxLoc(votes_, nullptr, &value, nullptr, &peak);
    if (!(value > 0.0)) break;
    candidates[n] = cv::Point2d(c0.x - half + peak.x, c0.y - half + peak.y);
    cv::circle(votes_, peak, static_cast<int>(std::ceil(separation)), cv::Scalar(0), cv::FILLED);
  }
  for (int i = 0; i < n; ++i) {
    Spinner s;
    if (outline_about(candidates[i], p, s) && s.support > spinner.support &&
        std::hypot(s.centre.x - hub.x, s.centre.y - hub.y) <= reach)
      spinner = s;
  }
  return spinner.support > 0.0;
}

void SpinnerFinder::vote_centres(cv::Point origin, int side, const SpinnerParams& p) {
  // Each outline pixel votes for the centres one radius away along its gradient, on either
  // side: a straight edge spreads its votes over a band, a circle's meet at its centre. A vote
  // weighs its gradient over r: the outline against the sky outweighs the shading inside it,
  // and a circle's total does not grow with its size.
  votes_.create(side, side, CV_32F);
  votes_.setTo(0);
  const float min_sq = static_cast<float>(p.min_edge_contrast * p.min_edge_contrast);
  const int steps = static_cast<int>(r_hi_ - r_lo_) + 1;
  for (int y = 0; y < roi_.height; ++y) {
    const float* gxr = gx_.ptr<float>(y);
    const float* gyr = gy_.ptr<float>(y);
    for (int x = 0; x < roi_.width; ++x) {
      const float m2 = gxr[x] * gxr[x] + gyr[x] * gyr[x];
      if (m2 < min_sq) continue;
      const float m = std::sqrt(m2);
      const float ux = gxr[x] / m, uy = gyr[x] / m;
      const float px = static_cast<float>(roi_.x + x - origin.x);
      const float py = static_cast<float>(roi_.y + y - origin.y);
      for (int k = 0; k < steps; ++k) {
        const float r = static_cast<float>(r_lo_) + k;
        const float w = m / r;
        for (const float s : {r, -r}) {
          const int vx = static_cast<int>(std::lround(px + s * ux));
          const int vy = static_cast<int>(std::lround(py + s * uy));
          if (vx >= 0 && vy >= 0 && vx < side && vy < side) votes_.at<float>(vy, vx) += w;
        }
      }
    }
  }
  cv::GaussianBlur(votes_, votes_, cv::Size(3, 3), 0.0);
}

bool SpinnerFinder::outline_about(cv::Point2d centre, const SpinnerParams& p, Spinner& spinner) {
  // On rays from the centre the outline is where the gradient along the ray peaks. Shading
  // bands inside it peak too: its radius is the largest that most rays agree on, and each
  // ray's peak nearest that radius is a point of it.
  const double cos_max = std::cos(deg2rad(p.max_misalignment_deg));
  const double step = 0.5;
  const int samples = static_cast<int>((r_hi_ - r_lo_ + 3.0) / step) + 1;
  const double first = r_lo_ - 1.5;
  const int bins = static_cast<int>(std::ceil(r_hi_)) + 3;
  agree_.assign(bins, 0);
  peaks_.assign(static_cast<size_t>(p.rays) * samples, NAN);
  strength_.resize(samples);
  for (int k = 0; k < p.rays; ++k) {
    const double t = 2.0 * kPi * k / p.rays;
    const cv::Point2d u(std::cos(t), std::sin(t));
    for (int i = 0; i < samples; ++i) {
      strength_[i] = 0.0;
      const double x = centre.x + (first + i * step) * u.x - roi_.x;
      const double y = centre.y + (first + i * step) * u.y - roi_.y;
      if (x < 0.0 || y < 0.0 || x >= roi_.width - 1 || y >= roi_.height - 1) continue;
      const double gx = bilinear(gx_, x, y), gy = bilinear(gy_, x, y);
      const double along = std::abs(gx * u.x + gy * u.y);
      const double magnitude = std::hypot(gx, gy);
      if (magnitude >= p.min_edge_contrast && along >= cos_max * magnitude) strength_[i] = along;
    }
    seen_.assign(bins, 0);
    for (int i = 1; i + 1 < samples; ++i) {
      if (!(strength_[i] > 0.0 && strength_[i] >= strength_[i - 1] &&
            strength_[i] > strength_[i + 1]))
        continue;
      // Sub-sample peak of a parabola through the three samples.
      const double l = strength_[i - 1], c = strength_[i], r = strength_[i + 1];
      const double denominator = l - 2.0 * c + r;
      const double shift = denominator < 0.0 ? 0.5 * (l - r) / denominator : 0.0;
      const double radius = first + (i + shift) * step;
      peaks_[static_cast<size_t>(k) * samples + i] = radius;
      const int bin = static_cast<int>(std::lround(radius));
      for (int b = bin - 1; b <= bin + 1; ++b)
        if (b >= 0 && b < bins) seen_[b] = 1;
    }
    for (int b = 0; b < bins; ++b)
      agree_[b] += seen_[b];
  }
  int outermost = -1;
  for (int b = static_cast<int>(std::ceil(r_lo_)); b < bins && b <= r_hi_; ++b)
    if (agree_[b] >= p.min_support * p.rays) outermost = b;
  if (outermost < 0) return false;

  outline_.clear();
  for (int k = 0; k < p.rays; ++k) {
    double nearest = NAN;
    for (int i = 0; i < samples; ++i) {
      const double r = peaks_[static_cast<size_t>(k) * samples + i];
      if (std::isfinite(r) && std::abs(r - outermost) <= 1.5 &&
          !(std::abs(nearest - outermost) <= std::abs(r - outermost)))
        nearest = r;
    }
    const double t = 2.0 * kPi * k / p.rays;
    if (std::isfinite(nearest))
      outline_.emplace_back(centre.x + nearest * std::cos(t), centre.y + nearest * std::sin(t));
  }
  cv::Point2d fitted;
  double radius = 0.0;
  if (!fit_circle(outline_, fitted, radius)) return false;
  // Once more without the points off the circle: blade edges where a ray crosses one near it.
  kept_.clear();
  for (const cv::Point2d& q : outline_)
    if (std::abs(std::hypot(q.x - fitted.x, q.y - fitted.y) - radius) <= p.max_residual_px)
      kept_.push_back(q);
  const double support = static_cast<double>(kept_.size()) / p.rays;
  if (support < p.min_support || !fit_circle(kept_, fitted, radius)) return false;
  if (!(radius >= r_lo_ - 1.0 && radius <= r_hi_ + 1.0)) return false;
  spinner.centre = cv::Point2f(fitted);
  spinner.radius_px = static_cast<float>(radius);
  spinner.support = support;
  return true;
}

}  // namespace turbinenav

#include "turbinenav/estimation/tower_edges.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace turbinenav {

namespace {

constexpr int kMaxRows = 256;

struct Peak {
  double y, x;
};

// Sub-pixel column of the strongest horizontal gradient within `search` of x0.
bool gradient_peak(const cv::Mat& img, int row, double x0, double search, double min_gradient,
                   double& x) {
  const int lo = std::max(1, static_cast<int>(std::floor(x0 - search)));
  const int hi = std::min(img.cols - 2, static_cast<int>(std::ceil(x0 + search)));
  if (hi - lo < 2) return false;
  const uchar* p = img.ptr<uchar>(row);
  auto g = [&](int c) { return std::abs(0.5 * (static_cast<int>(p[c + 1]) - p[c - 1])); };
  int best = -1;
  double best_g = min_gradient;
  for (int c = lo; c <= hi; ++c) {
    const double v = g(c);
    if (v > best_g) best_g = v, best = c;
  }
  if (best < 0 || best == lo || best == hi) return false;
  const double a = g(best - 1), b = g(best), c = g(best + 1);
  const double den = a - 2.0 * b + c;
  x = best + (std::abs(den) > 1e-9 ? std::clamp(0.5 * (a - c) / den, -0.5, 0.5) : 0.0);
  return true;
}

// Least squares x = a + b y, refitted without points beyond 3 robust sigmas.
bool robust_line(std::array<Peak, kMaxRows>& peaks, int n, int min_points, EdgeLine& line) {
  std::array<char, kMaxRows> use;
  std::fill(use.begin(), use.begin() + n, 1);
  for (int round = 0; round < 4; ++round) {
    double sy = 0, sx = 0, syy = 0, syx = 0;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      if (!use[i]) continue;
      sy += peaks[i].y, sx += peaks[i].x, syy += peaks[i].y * peaks[i].y,
          syx += peaks[i].y * peaks[i].x;
      ++m;
    }
    if (m < min_points) return false;
    const double den = m * syy - sy * sy;
    if (std::abs(den) < 1e-9) return false;
    line.b = (m * syx - sy * sx) / den;
    line.a = (sx - line.b * sy) / m;
    std::array<double, kMaxRows> residual;
    int k = 0;
    for (int i = 0; i < n; ++i)
      if (use[i]) residual[k++] = std::abs(peaks[i].x - line.x_at(peaks[i].y));
    std::nth_element(residual.begin(), residual.begin() + k / 2, residual.begin() + k);
    const double limit = std::max(0.5, 3.0 * 1.4826 * residual[k / 2]);
    bool dropped = false;
    double ss = 0.0;
    line.points = 0;
    for (int i = 0; i < n; ++i) {
      if (!use[i]) continue;
      const double r = peaks[i].x - line.x_at(peaks[i].y);
      if (std::abs(r) > limit) {
        use[i] = 0;
        dropped = true;
      } else {
        ss += r * r;
        ++line.points;
      }
    }
    line.rms_px = line.points > 0 ? std::sqrt(ss / line.points) : NAN;
    if (!dropped) break;
  }
  return line.points >= min_points;
}

bool fit_edge(const cv::Mat& img, const Segment& hough, double y_from, double y_to,
              const TowerEdgeParams& p, EdgeLine& line) {
  std::array<Peak, kMaxRows> peaks;
  const int rows = std::clamp(p.max_rows, 2, kMaxRows);
  int n = 0;
  for (int k = 0; k < rows; ++k) {
    const double y = y_from + (y_to - y_from) * (k + 0.5) / rows;
    const int row = static_cast<int>(std::lround(y));
    double x;
    if (gradient_peak(img, row, x_at_y(hough, static_cast<float>(row)), p.search_px, p.min_gradient,
                      x))
      peaks[n++] = {static_cast<double>(row), x};
  }
  line = EdgeLine{};
  if (!robust_line(peaks, n, p.min_points, line)) {
    line = EdgeLine{};
    return false;
  }
  return true;
}

}  // namespace

bool fit_tower_edges(const cv::Mat& smoothed, const Tower& tower, const TowerEdgeParams& params,
                     TowerEdges& edges) {
  edges = TowerEdges{};
  const double y_from = std::max(0.0, tower.top.y + params.top_margin_px);
  const double y_to = smoothed.rows - 2.0;
  if (y_to - y_from < params.min_points) return false;
  edges.y_from = y_from;
  edges.y_to = y_to;
  fit_edge(smoothed, tower.left, y_from, y_to, params, edges.left);
  if (tower.two_edges) fit_edge(smoothed, tower.right, y_from, y_to, params, edges.right);
  return edges.ok();
}

}  // namespace turbinenav

#include "turbinenav/vision/blades.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "turbinenav/angles.hpp"

namespace turbinenav {

void select_blade_segments(const std::vector<Segment>& lines, const std::vector<char>& excluded,
                           cv::Point2f centre, float radius, std::vector<int>& selected,
                           std::vector<double>& directions_deg) {
  selected.clear();
  directions_deg.clear();
  const float r2 = radius * radius;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    if (excluded[i]) continue;
    const Segment& s = lines[i];
    const cv::Point2f da = s.a - centre;
    const cv::Point2f db = s.b - centre;
    const float a2 = da.dot(da);
    const float b2 = db.dot(db);
    if (std::min(a2, b2) > r2) continue;
    const bool a_inner = a2 <= b2;
    selected.push_back(i);
    directions_deg.push_back(a_inner ? direction_deg(s.a, s.b) : direction_deg(s.b, s.a));
  }
}

void group_blades(const std::vector<Segment>& lines, const std::vector<int>& selected,
                  const std::vector<double>& directions_deg, double tolerance_deg,
                  std::vector<Blade>& blades) {
  blades.clear();
  const size_t n = selected.size();
  if (n == 0) return;
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return directions_deg[a] < directions_deg[b]; });

  // Start the sweep after the largest angular gap so that no group straddles it.
  size_t start = 0;
  double widest = -1.0;
  for (size_t k = 0; k < n; ++k) {
    const double here = directions_deg[order[k]];
    const double next = k + 1 < n ? directions_deg[order[k + 1]] : directions_deg[order[0]] + 360.0;
    if (next - here > widest) {
      widest = next - here;
      start = (k + 1) % n;
    }
  }

  struct Accumulator {
    double sx = 0.0, sy = 0.0;
  } acc;
  double previous = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const size_t idx = order[(start + k) % n];
    const double angle = directions_deg[idx];
    if (k == 0 || angle_between_deg(angle, previous) > tolerance_deg) {
      if (k > 0) blades.back().angle_deg = wrap_deg(rad2deg(std::atan2(acc.sx, acc.sy)));
      blades.emplace_back();
      acc = {};
    }
    const float len = lines[selected[idx]].length();
    Blade& b = blades.back();
    b.lines.push_back(selected[idx]);
    b.length_sum += len;
    acc.sx += len * std::sin(deg2rad(angle));
    acc.sy += len * std::cos(deg2rad(angle));
    previous = angle;
  }
  blades.back().angle_deg = wrap_deg(rad2deg(std::atan2(acc.sx, acc.sy)));
}

void vote_blades(std::vector<Blade>& blades, const BladeParams& params,
                 std::vector<Blade>& rejected) {
  rejected.clear();
  for (Blade& b : blades)
    b.votes = 0;
  for (size_t i = 0; i < blades.size(); ++i) {
    for (size_t j = i + 1; j < blades.size(); ++j) {
      const double between = angle_between_deg(blades[i].angle_deg, blades[j].angle_deg);
      if (std::abs(between - params.vote_angle_deg) > params.vote_tolerance_deg) {
        ++blades[i].votes;
        ++blades[j].votes;
      }
    }
  }
  auto is_false = [&](const Blade& b) { return b.votes >= params.vote_limit; };
  for (const Blade& b : blades)
    if (is_false(b)) rejected.push_back(b);
  blades.erase(std::remove_if(blades.begin(), blades.end(), is_false), blades.end());
}

namespace {

bool consistent(const Blade& a, const Blade& b, const BladeParams& p) {
  const double between = angle_between_deg(a.angle_deg, b.angle_deg);
  return std::abs(between - p.vote_angle_deg) <= p.vote_tolerance_deg;
}

}  // namespace

bool is_rotor(const std::vector<Blade>& blades, const BladeParams& params) {
  if (blades.size() < 2 || blades.size() > 3) return false;
  for (size_t i = 0; i < blades.size(); ++i)
    for (size_t j = i + 1; j < blades.size(); ++j)
      if (!consistent(blades[i], blades[j], params)) return false;
  return true;
}

bool best_rotor(const std::vector<Blade>& groups, const BladeParams& params,
                std::vector<Blade>& rotor, std::vector<Blade>& rest) {
  const size_t n = groups.size();
  float best = 0.f;
  size_t pick[3] = {0, 0, 0};
  int picked = 0;
  for (int size = 3; size >= 2 && picked == 0; --size) {
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = i + 1; j < n; ++j) {
        if (!consistent(groups[i], groups[j], params)) continue;
        if (size == 2) {
          const float len = groups[i].length_sum + groups[j].length_sum;
          if (len > best) best = len, pick[0] = i, pick[1] = j, picked = 2;
          continue;
        }
        for (size_t k = j + 1; k < n; ++k) {
          if (!consistent(groups[i], groups[k], params) ||
              !consistent(groups[j], groups[k], params))
            continue;
          const float len = groups[i].length_sum + groups[j].length_sum + groups[k].length_sum;
          if (len > best) best = len, pick[0] = i, pick[1] = j, pick[2] = k, picked = 3;
        }
      }
    }
  }
  rotor.clear();
  rest.clear();
  for (size_t i = 0; i < n; ++i) {
    const bool chosen = std::find(pick, pick + picked, i) != pick + picked;
    (chosen ? rotor : rest).push_back(groups[i]);
  }
  return picked > 0;
}

}  // namespace turbinenav

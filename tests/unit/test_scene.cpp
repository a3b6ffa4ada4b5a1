#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "rendered.hpp"
#include "turbinenav/scene/scenario.hpp"

using namespace turbinenav;
using turbinenav::test::easy_view;
using turbinenav::test::render;

namespace {

// Sub-pixel column where a row's grey level crosses halfway between the
// levels `reach` pixels either side of `guess`.
double halfway_crossing(const cv::Mat& grey, int row, double guess, int reach) {
  const uchar* p = grey.ptr<uchar>(row);
  const int g = static_cast<int>(std::lround(guess));
  const double level = 0.5 * (p[g - reach] + p[g + reach]);
  for (int x = g - reach; x < g + reach; ++x) {
    const double a = p[x] - level, b = p[x + 1] - level;
    if (a == 0.0) return x;
    if ((a < 0) != (b < 0)) return x + a / (a - b);
  }
  return NAN;
}

}  // namespace

TEST(Scene, PoseFacingHubGivesTheAskedDistanceAndYaw) {
  for (double yaw : {-40.0, -5.0, 0.0, 12.0, 45.0}) {
    SceneSpec s = easy_view(37.0, yaw);
    const GroundTruth gt = compute_ground_truth(s);
    EXPECT_NEAR(gt.distance_tower_m, 37.0, 1e-6) << yaw;
    EXPECT_NEAR(gt.yaw_deg, yaw, 1e-6) << yaw;
  }
}

TEST(Scene, PositiveYawMeansTheUavMustMoveRight) {
  // Rotor faces south; the camera is east of the axis, looking north at it.
  SceneSpec s;
  s.turbine.rotor_heading_deg = 180.0;
  s.pose.position = {20.0, -40.0, s.turbine.rotor_centre().z()};
  s.pose.heading_deg = rad2deg(std::atan2(-20.0, 40.0));
  const GroundTruth gt = compute_ground_truth(s);
  // Its right is east, away from the axis: it must move left.
  EXPECT_LT(gt.yaw_deg, -20.0);
  // And the hub shows left of the tower (eq. 4 has the sign of delta).
  EXPECT_LT(gt.hub_px.x(), gt.tower_axis_x_at(gt.hub_px.y()));
}

TEST(Scene, BladeAnglesFromTheFrontFollowTheRotorPhase) {
  SceneSpec s = easy_view(50.0, 0.0, 0.0);
  s.pose = pose_facing_hub(s.turbine, 50.0, 0.0);
  const GroundTruth gt = compute_ground_truth(s);
  EXPECT_NEAR(gt.blade_angles_deg[0], 0.0, 0.5);
  EXPECT_NEAR(gt.blade_angles_deg[1], 120.0, 0.5);
  EXPECT_NEAR(gt.blade_angles_deg[2], 240.0, 0.5);
  EXPECT_NEAR(gt.hub_px.x(), 239.5, 1e-6);
  EXPECT_NEAR(gt.hub_px.y(), 134.5, 1e-6);
}

TEST(Scene, TheSpinnerIsDrawnAtTheTrueHub) {
  SceneSpec with = easy_view(40.0, 15.0);
  SceneSpec without = with;
  without.turbine_present = false;
  const auto a = render(with);
  const auto b = render(without);
  const int x = static_cast<int>(std::lround(a.truth.hub_px.x()));
  const int y = static_cast<int>(std::lround(a.truth.hub_px.y()));
  EXPECT_GT(std::abs(a.grey.at<uchar>(y, x) - b.grey.at<uchar>(y, x)), 15);
  EXPECT_TRUE(a.truth.hub_in_view);
  EXPECT_TRUE(a.truth.tower_in_view);
  EXPECT_TRUE(a.truth.tower_reaches_bottom);
}

TEST(Scene, TowerOutlineInTheTruthMatchesTheDrawnEdgesToSubPixel) {
  SceneSpec s = easy_view(35.0, 20.0);
  s.sensor.noise_sigma = 0.0;
  s.sensor.blur_sigma = 0.0;
  s.sensor.supersample = 6;
  s.world.sky = Sky::kOvercast;  // flat background, flat light
  s.world.terrain = Terrain::kSea;
  const auto r = render(s);
  int checked = 0;
  double worst = 0.0;
  for (int row = 171; row < 260; row += 7) {  // below the nacelle's shadow
    const double left = r.truth.tower_left_x[row];
    const double right = r.truth.tower_right_x[row];
    ASSERT_FALSE(std::isnan(left));
    const double l = halfway_crossing(r.grey, row, left, 3);
    const double rr = halfway_crossing(r.grey, row, right, 3);
    if (std::isnan(l) || std::isnan(rr)) continue;
    worst = std::max({worst, std::abs(l - left), std::abs(rr - right)});
    if (getenv("VERBOSE"))
      printf("row %d left %.2f vs %.2f right %.2f vs %.2f\n", row, l, left, rr, right);
    ++checked;
  }
  EXPECT_GE(checked, 10);
  EXPECT_LT(worst, 0.3);  // mostly the 8-bit quantisation of the crossing
}

TEST(Scene, NothingInViewWhenLookingAway) {
  SceneSpec s = easy_view(40.0, 0.0);
  s.pose.heading_deg += 180.0;
  const GroundTruth gt = compute_ground_truth(s);
  EXPECT_FALSE(gt.hub_in_view);
  EXPECT_FALSE(gt.turbine_in_view);
  s.turbine_present = false;
  EXPECT_FALSE(compute_ground_truth(s).turbine_in_view);
}

TEST(Scene, RenderingIsDeterministicAndNoiseFollowsTheSeed) {
  SceneSpec s = easy_view();
  s.sensor.noise_sigma = 3.0;
  const auto a = render(s);
  const auto b = render(s);
  EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
  s.seed += 1;
  const auto c = render(s);
  EXPECT_GT(cv::norm(a.bgr, c.bgr, cv::NORM_L1), 0.0);
}

TEST(Scene, OvercastHasLessContrastThanClearSky) {
  auto contrast = [](Sky sky) {
    SceneSpec s = easy_view(40.0, 0.0);
    s.world.sky = sky;
    s.sensor.noise_sigma = 0.0;
    const auto r = render(s);
    const int row = 200;
    const double mid = 0.5 * (r.truth.tower_left_x[row] + r.truth.tower_right_x[row]);
    const double tower = r.grey.at<uchar>(row - 100, static_cast<int>(mid));  // under the hub
    const double sky_level = r.grey.at<uchar>(10, 10);
    return std::abs(tower - sky_level);
  };
  EXPECT_LT(contrast(Sky::kOvercast), contrast(Sky::kClear));
}

TEST(Scene, UavPartsDarkenTheBottomCorners) {
  SceneSpec s = easy_view();
  s.sensor.noise_sigma = 0.0;
  const auto plain = render(s);
  s.uav.landing_gear = true;
  s.uav.gear_reach = 0.5;
  const auto gear = render(s);
  const cv::Rect corner(0, 230, 160, 40);
  EXPECT_LT(cv::mean(gear.grey(corner))[0], cv::mean(plain.grey(corner))[0] - 5.0);
}

TEST(Scene, ApproachSequenceClosesInOnTheAxis) {
  const auto seq = approach_sequence(Intrinsics::from_hfov(480, 270, 60.0), 20, 3);
  ASSERT_EQ(seq.size(), 20u);
  const GroundTruth first = compute_ground_truth(seq.front());
  const GroundTruth last = compute_ground_truth(seq.back());
  EXPECT_NEAR(first.distance_tower_m, 70.0, 1.0);
  EXPECT_NEAR(last.distance_tower_m, 30.0, 1.0);
  EXPECT_GT(first.yaw_deg, 30.0);
  EXPECT_NEAR(last.yaw_deg, 0.0, 1.0);
  for (const auto& s : seq)
    EXPECT_TRUE(compute_ground_truth(s).hub_in_view);
}

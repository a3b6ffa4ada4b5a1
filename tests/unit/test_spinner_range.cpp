#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rendered.hpp"
#include "turbinenav/estimation/spinner_range.hpp"
#include "turbinenav/nav/navigator.hpp"
#include "turbinenav/sim/closed_loop.hpp"

using namespace turbinenav;

TEST(SpinnerRange, TheOutlineGivesTheTowersRangeOnAndOffTheAxis) {
  // Varied views' figures are the accuracy test's; here the formula on rendered spinners.
  Detector detector;
  for (const double distance : {35.0, 50.0}) {
    for (const double yaw : {0.0, 20.0}) {
      const SceneSpec s = test::easy_view(distance, yaw);
      const test::Rendered f = test::render(s);
      const Detection& d = detector.detect(f.grey, s.pose.roll_deg);
      ASSERT_TRUE(d.found) << distance << " m " << yaw << " deg";
      ASSERT_GT(d.spinner.radius_px, 0.f) << distance << " m " << yaw << " deg";
      const TurbineModel model = s.turbine.data_sheet();
      const double truth = f.truth.distance_tower_m;
      const RangeEstimate known =
          range_from_spinner(d.spinner, s.pose.pitch_deg, f.truth.yaw_deg, s.intrinsics, model);
      const RangeEstimate unknown =
          range_from_spinner(d.spinner, s.pose.pitch_deg, NAN, s.intrinsics, model);
      ASSERT_TRUE(known.ok());
      ASSERT_TRUE(unknown.ok());
      EXPECT_STREQ(known.reason, "spinner");
      std::printf(
          "%2.0f m %2.0f deg: %.2f m on the yaw (sigma %.2f), %.2f m on none (sigma %.2f)\n", truth,
          f.truth.yaw_deg, known.distance_m, known.sigma_m, unknown.distance_m, unknown.sigma_m);
      EXPECT_NEAR(known.distance_m, truth, 0.05 * truth);
      EXPECT_NEAR(known.distance_m, truth, 3.0 * known.sigma_m);
      // Not knowing the yaw widens the sigma over what it moves the range by.
      EXPECT_GT(unknown.sigma_m, known.sigma_m);
      EXPECT_NEAR(unknown.distance_m, truth, 3.0 * unknown.sigma_m);
    }
  }
}

TEST(SpinnerRange, NoDiameterInTheDataSheetOrNoOutlineIsNoRange) {
  Spinner spinner;
  const Intrinsics k = Intrinsics::from_hfov(480, 270, 60.0);
  spinner.centre = {static_cast<float>(k.cx), static_cast<float>(k.cy)};
  spinner.radius_px = 15.f;
  TurbineModel model;
  EXPECT_FALSE(range_from_spinner(spinner, 0.0, 0.0, k, model).ok());
  EXPECT_STREQ(range_from_spinner(spinner, 0.0, 0.0, k, model).reason, "no-spinner");
  model.spinner_diameter = 3.4;
  const RangeEstimate r = range_from_spinner(spinner, 0.0, 0.0, k, model);
  ASSERT_TRUE(r.ok());
  // On the axis, at the principal point: the rotor centre at R / sin(atan(r / f)), the
  // tower's axis hub_offset behind it.
  const double expected = 1.7 / std::sin(std::atan(15.0 / k.fx)) + model.hub_offset;
  EXPECT_NEAR(r.distance_m, expected, 1e-6);
  Spinner none;
  EXPECT_FALSE(range_from_spinner(none, 0.0, 0.0, k, model).ok());
}

TEST(SpinnerRange, ANavigatorHasARangeWhereTheBladePointingDownHidesTheTower) {
  // Closed-loop flight 13 holding in T2 48.5 m out, 5 deg off the axis: the blade pointing down
  // stands in front of the whole tower in view, which gives no range (session 25: it held there
  // until the time ran out).
  const LoopFlight flight = random_loop_flights(14)[13];
  auto run = [&](const NavigatorParams& p, double& truth_m) {
    Navigator navigator(p);
    for (int i = 0; i < 40; ++i) {
      SceneSpec spec = flight.scene;
      spec.pose.position = Eigen::Vector3d(-27.855, 39.647, 84.052);
      spec.pose.heading_deg = 145.11;
      spec.pose.roll_deg = spec.pose.pitch_deg = 0.0;
      spec.seed = 11 + i;
      const test::Rendered r = test::render(spec);
      navigator.process(r.grey, 0.1 * i, 0.0, 0.0, spec.intrinsics);
      truth_m = r.truth.distance_tower_m;
    }
    return navigator.last();
  };
  NavigatorParams p;
  p.turbine = flight.scene.turbine.data_sheet();
  double truth_m = NAN;
  const NavFrame with_spinner = run(p, truth_m);
  std::printf("at %.1f m: %.2f m (sigma %.2f)\n", truth_m, with_spinner.distance_m,
              with_spinner.distance_sigma_m);
  ASSERT_TRUE(with_spinner.fresh);
  EXPECT_NEAR(with_spinner.distance_m / truth_m, 1.0, 0.03);
  p.turbine.spinner_diameter = 0.0;
  const NavFrame without = run(p, truth_m);
  ASSERT_TRUE(without.fresh);
  EXPECT_FALSE(std::isfinite(without.distance_m));
}

TEST(SpinnerRange, OneTowerEdgeOnTheSpinnersRangeGivesTheFirstYawByTheRotorsShape) {
  // Closed-loop flight 28, 46 m out and 24 deg off the axis: the blade pointing down stands in
  // front of the tower's right edge, so neither the tower's width nor the gap is measured. With
  // the spinner's range but no yaw known it held in T2 for 120 s.
  const LoopFlight flight = random_loop_flights(29)[28];
  auto run = [&](const NavigatorParams& p, double& truth_deg, YawEstimate& last) {
    Navigator navigator(p);
    for (int i = 0; i < 40; ++i) {
      SceneSpec spec = flight.scene;
      spec.pose.position = Eigen::Vector3d(3.021, 45.662, 82.828);
      spec.pose.heading_deg = 187.97;
      spec.pose.roll_deg = spec.pose.pitch_deg = 0.0;
      spec.seed = 3 + i;
      const test::Rendered r = test::render(spec);
      navigator.process(r.grey, 0.1 * i, 0.0, 0.0, spec.intrinsics);
      truth_deg = r.truth.yaw_deg;
      if (navigator.last().fresh) last = navigator.estimate().yaw;
    }
    return navigator.last();
  };
  NavigatorParams p;
  p.turbine = flight.scene.turbine.data_sheet();
  double truth_deg = NAN;
  YawEstimate last;
  const NavFrame f = run(p, truth_deg, last);
  std::printf("at %+.1f deg: %+.1f deg (sigma %.1f)\n", truth_deg, f.yaw_deg, f.yaw_sigma_deg);
  ASSERT_TRUE(std::isfinite(f.yaw_deg));
  EXPECT_NEAR(f.yaw_deg, truth_deg, 3.0);
  EXPECT_EQ(last.source, YawEstimate::Source::kOneEdge);
  // Without a range the edge says nothing.
  p.turbine.spinner_diameter = 0.0;
  EXPECT_FALSE(std::isfinite(run(p, truth_deg, last).yaw_deg));
}

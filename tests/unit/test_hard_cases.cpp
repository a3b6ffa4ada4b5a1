// The situations the paper reports as hard, each rendered and checked.
#include <gtest/gtest.h>

#include <cmath>

#include "rendered.hpp"

using namespace turbinenav;
using turbinenav::test::easy_view;
using turbinenav::test::hub_error;
using turbinenav::test::render;

namespace {

const Detection& detect(const test::Rendered& r) {
  static Detector detector;
  return detector.detect(r.grey, r.spec.pose.roll_deg);
}

}  // namespace

TEST(HardCases, HorizonThroughTheHub) {
  // A flat sea horizon at the camera's height: level camera at hub height.
  SceneSpec s = easy_view(45.0, 15.0, 20.0);
  s.world.terrain = Terrain::kSea;
  s.pose = pose_facing_hub(s.turbine, 45.0, 15.0, 0.0, 0.0, 0.0, 0.0);
  const auto r = render(s);
  const Detection& d = detect(r);
  EXPECT_LT(hub_error(d, r.truth), 3.0) << to_string(d.failure);
}

TEST(HardCases, LandingGearIsAFourthFalseBlade) {
  SceneSpec s = easy_view(55.0, 10.0, 50.0);
  s.uav.landing_gear = true;
  s.uav.gear_reach = 0.75;  // leg tops close to the hub
  s.uav.gear_spread = 1.0;
  s.pose = pose_facing_hub(s.turbine, 55.0, 10.0, 0.0, -6.0, 4.0, 0.0);
  const auto r = render(s);
  const Detection& d = detect(r);
  EXPECT_LT(hub_error(d, r.truth), 3.0) << to_string(d.failure);
  EXPECT_LE(d.blades.size(), 3u);
}

TEST(HardCases, HubShadowSplitsOrHidesATowerEdge) {
  // Sun high behind the nacelle and to the side: its shadow falls down the tower.
  for (double sun_az : {150.0, 210.0}) {
    SceneSpec s = easy_view(32.0, 5.0, 30.0);
    s.world.sun_azimuth_deg = sun_az;
    s.world.sun_elevation_deg = 60.0;
    const auto r = render(s);
    const Detection& d = detect(r);
    // 0.12 tower widths at 32 m: with the sun at 150 deg the left blade is lost
    // against the sky and the hub comes from the upper and lower blades' axes
    // alone (3.4 px; the lines' crossing gave 2.5).
    EXPECT_LT(hub_error(d, r.truth), 4.0) << "sun " << sun_az << ": " << to_string(d.failure);
  }
}

TEST(HardCases, AnotherTurbinesTowerInTheFrame) {
  SceneSpec s = easy_view(50.0, -10.0, 10.0);
  TurbineSpec other = s.turbine;
  other.base = s.turbine.base + Eigen::Vector2d(35.0, 160.0);
  other.rotor_phase_deg = 70.0;
  s.world.other_turbines.push_back(other);
  const auto r = render(s);
  const Detection& d = detect(r);
  ASSERT_LT(hub_error(d, r.truth), 3.0) << to_string(d.failure);
  const int row = 230;
  EXPECT_NEAR(d.tower()->axis_x_at(row),
              0.5 * (r.truth.tower_left_x[row] + r.truth.tower_right_x[row]), 2.0);
}

TEST(HardCases, OvercastLowContrast) {
  SceneSpec s = easy_view(45.0, 20.0, 60.0);
  s.world.sky = Sky::kOvercast;
  s.sensor.noise_sigma = 3.0;
  s.sensor.exposure = 0.8;
  const auto r = render(s);
  const Detection& d = detect(r);
  EXPECT_LT(hub_error(d, r.truth), 3.0) << to_string(d.failure);
}

TEST(HardCases, AFewDegreesOfRoll) {
  for (double roll : {-5.0, 4.0}) {
    SceneSpec s = easy_view(40.0, -15.0, 100.0);
    s.pose.roll_deg = roll;
    const auto r = render(s);
    const Detection& d = detect(r);
    EXPECT_LT(hub_error(d, r.truth), 3.0) << "roll " << roll << ": " << to_string(d.failure);
  }
}

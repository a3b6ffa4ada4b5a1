// The rules of what goes to the autopilot, with a simulated clock: rates,
// holds on stale or untracked vision, GUIDED and armed required, clamps, the
// autopilot's heartbeat lost.
#include <gtest/gtest.h>

#include <cmath>

#include "turbinenav/angles.hpp"
#include "turbinenav/autopilot/session.hpp"

using namespace turbinenav;
using namespace turbinenav::mavlink;

namespace {

// The autopilot side: heartbeats in a mode, and what it received.
struct Autopilot {
  Encoder enc{1, 1};
  Parser parser;
  std::vector<Frame> frames;

  std::vector<std::uint8_t> heartbeat(std::uint32_t mode, bool armed) {
    Heartbeat hb;
    hb.type = kTypeQuadrotor;
    hb.autopilot = kAutopilotArdupilot;
    hb.custom_mode = mode;
    hb.base_mode = kModeFlagCustomModeEnabled | (armed ? kModeFlagSafetyArmed : 0);
    std::vector<std::uint8_t> out;
    enc.encode(hb, out);
    return out;
  }
  void hear(const std::vector<std::uint8_t>& bytes) {
    parser.feed(bytes.data(), bytes.size(), frames);
  }
  int count(std::uint32_t id) const {
    int n = 0;
    for (const Frame& f : frames)
      n += f.msgid == id;
    return n;
  }
  std::vector<SetPositionTargetLocalNed> setpoints() const {
    std::vector<SetPositionTargetLocalNed> v;
    for (const Frame& f : frames)
      if (f.msgid == SetPositionTargetLocalNed::kId)
        v.push_back(unpack_set_position_target(f.payload));
    return v;
  }
};

// Runs the session from t0 to t1 at 100 Hz, the autopilot sending a heartbeat every second.
void run(AutopilotSession& s, Autopilot& ap, double t0, double t1,
         std::uint32_t mode = kCopterModeGuided, bool armed = true, bool autopilot_talks = true) {
  for (double t = t0; t < t1 - 1e-9; t += 0.01) {
    if (autopilot_talks && std::fmod(t + 1e-9, 1.0) < 0.01) {
      const auto hb = ap.heartbeat(mode, armed);
      s.receive(hb.data(), hb.size(), t);
    }
    std::vector<std::uint8_t> out;
    s.tick(t, out);
    ap.hear(out);
  }
}

VisionCommand moving(double t) {
  VisionCommand c;
  c.time_s = t;
  c.tracked = true;
  c.forward = 1.0;
  c.right = -0.5;
  c.down = 0.2;
  c.yaw_rate = 10.0;
  return c;
}

}  // namespace

TEST(AutopilotSession, HeartbeatAtOneHertzAndSetpointsAtTheRate) {
  AutopilotSession s({});
  Autopilot ap;
  for (double t = 0; t < 10.0; t += 0.1) {
    s.set_command(moving(t));
    run(s, ap, t, t + 0.1);
  }
  EXPECT_NEAR(ap.count(Heartbeat::kId), 10, 1);
  EXPECT_NEAR(ap.count(SetPositionTargetLocalNed::kId), 100, 2);
  const auto sp = ap.setpoints().back();
  EXPECT_EQ(sp.coordinate_frame, kFrameBodyOffsetNed);
  EXPECT_EQ(sp.type_mask, kTypeMaskVelocityYawRate);
  EXPECT_FLOAT_EQ(sp.vx, 1.0f);
  EXPECT_FLOAT_EQ(sp.vy, -0.5f);
  EXPECT_FLOAT_EQ(sp.vz, 0.2f);
  EXPECT_NEAR(sp.yaw_rate, 10.0 * kPi / 180.0, 1e-6);
}

TEST(AutopilotSession, StaleCommandBecomesAHoldWithinTimeoutPlusOnePeriod) {
  SessionParams p;
  p.command_timeout_s = 0.5;
  AutopilotSession s(p);
  Autopilot ap;
  s.set_command(moving(1.0));
  run(s, ap, 0.0, 1.0);  // the autopilot is heard first
  ap.frames.clear();
  run(s, ap, 1.0, 3.0);  // no new command after t = 1
  const auto sp = ap.setpoints();
  ASSERT_FALSE(sp.empty());
  // Motion set-points only until 1.0 + 0.5 + 0.1.
  int motion = 0;
  for (const auto& x : sp)
    motion += x.vx != 0.0f;
  EXPECT_GE(motion, 4);
  EXPECT_LE(motion, 7);
  EXPECT_EQ(sp.back().vx, 0.0f);
  EXPECT_EQ(sp.back().yaw_rate, 0.0f);
  EXPECT_GT(s.hold_setpoints(), 10u);
}

TEST(AutopilotSession, UntrackedTargetIsAHold) {
  AutopilotSession s({});
  Autopilot ap;
  VisionCommand c = moving(0.0);
  c.tracked = false;
  for (double t = 0; t < 3.0; t += 0.1) {
    c.time_s = t;
    s.set_command(c);
    run(s, ap, t, t + 0.1);
  }
  for (const auto& x : ap.setpoints()) {
    EXPECT_EQ(x.vx, 0.0f);
    EXPECT_EQ(x.vy, 0.0f);
    EXPECT_EQ(x.yaw_rate, 0.0f);
  }
  EXPECT_GT(ap.setpoints().size(), 20u);
}

TEST(AutopilotSession, NothingIsCommandedUnlessGuidedAndArmed) {
  auto setpoints_in = [](std::uint32_t mode, bool armed, bool talks, bool require) {
    SessionParams p;
    p.require_guided = require;
    AutopilotSession s(p);
    Autopilot ap;
    for (double t = 0; t < 3.0; t += 0.1) {
      s.set_command(moving(t));
      run(s, ap, t, t + 0.1, mode, armed, talks);
    }
    return ap.setpoints().size();
  };
  const std::uint32_t kLoiter = 5;
  EXPECT_GT(setpoints_in(kCopterModeGuided, true, true, true), 25u);
  EXPECT_EQ(setpoints_in(kLoiter, true, true, true), 0u);
  EXPECT_EQ(setpoints_in(kCopterModeGuided, false, true, true), 0u);
  EXPECT_EQ(setpoints_in(kCopterModeGuided, true, false, true), 0u);
  EXPECT_GT(setpoints_in(kLoiter, false, false, false), 25u);
}

TEST(AutopilotSession, CommandsAreClampedToTheLimits) {
  SessionParams p;
  p.max_forward = 0.5;
  p.max_lateral = 0.3;
  p.max_vertical = 0.1;
  p.max_yaw_rate = 5.0;
  AutopilotSession s(p);
  Autopilot ap;
  VisionCommand c = moving(0.0);
  c.forward = 9.0, c.right = -9.0, c.down = 9.0, c.yaw_rate = -90.0;
  for (double t = 0; t < 2.0; t += 0.1) {
    c.time_s = t;
    s.set_command(c);
    run(s, ap, t, t + 0.1);
  }
  const auto sp = ap.setpoints().back();
  EXPECT_FLOAT_EQ(sp.vx, 0.5f);
  EXPECT_FLOAT_EQ(sp.vy, -0.3f);
  EXPECT_FLOAT_EQ(sp.vz, 0.1f);
  EXPECT_NEAR(sp.yaw_rate, -5.0 * kPi / 180.0, 1e-6);
}

TEST(AutopilotSession, LostHeartbeatTurnsCommandsIntoHoldsAndIsReported) {
  AutopilotSession s({});
  Autopilot ap;
  for (double t = 0; t < 3.0; t += 0.1) {
    s.set_command(moving(t));
    run(s, ap, t, t + 0.1);
  }
  auto events = s.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().kind, SessionEvent::Kind::kAutopilotFound);
  EXPECT_TRUE(events.front().guided);
  ap.frames.clear();
  for (double t = 3.0; t < 8.0; t += 0.1) {
    s.set_command(moving(t));
    run(s, ap, t, t + 0.1, kCopterModeGuided, true, false);
  }
  events = s.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, SessionEvent::Kind::kAutopilotLost);
  // Heard last at t = 2; lost after 3 s: motion stops by t = 5.1, holds follow at the rate.
  const auto sp = ap.setpoints();
  ASSERT_GE(sp.size(), 45u);
  int motion = 0;
  for (const auto& p : sp)
    motion += p.vx != 0.0f;
  EXPECT_GE(motion, 18);
  EXPECT_LE(motion, 22);  // 3.0 .. 5.0 s at 10 Hz, and one period of slack
  EXPECT_EQ(sp.back().vx, 0.0f);
  EXPECT_EQ(sp.back().yaw_rate, 0.0f);
}

TEST(AutopilotSession, AttitudeTextsAndAcksBecomeEvents) {
  AutopilotSession s({});
  Autopilot ap;
  std::vector<std::uint8_t> bytes;
  Attitude a;
  a.roll = 0.1f;
  a.pitch = -0.2f;
  ap.enc.encode(a, bytes);
  StatusText t;
  t.text = "PreArm: GPS";
  ap.enc.encode(t, bytes);
  CommandAck k;
  k.command = 400;
  k.result = 4;
  ap.enc.encode(k, bytes);
  s.receive(bytes.data(), bytes.size(), 0.0);
  const auto e = s.take_events();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].kind, SessionEvent::Kind::kAttitude);
  EXPECT_NEAR(e[0].roll_deg, 5.7296, 1e-3);
  EXPECT_NEAR(e[0].pitch_deg, -11.459, 1e-3);
  EXPECT_EQ(e[1].text, "PreArm: GPS");
  EXPECT_EQ(e[2].command, 400);
  EXPECT_EQ(e[2].result, 4);
}

// Everything a user can tune on turbinenav, and the table that turns each
// tunable into a GObject property (name, blurb, range; the default is the
// core's own default, so there is one source of truth for it).
#pragma once

#include <string>

#include "property_table.hpp"
#include "turbinenav/nav/navigator.hpp"

namespace turbinenav {

enum class Updates { kNone = 0, kOnChange = 1, kEveryFrame = 2 };

struct ElementSettings {
  NavigatorParams nav;
  double hfov_deg = 60.0;
  double focal_px = 0.0;  // wins over hfov when > 0
  double mount_roll_deg = 0.0;
  double mount_pitch_deg = 0.0;
  bool gimbal = false;  // true: the camera stays level, the vehicle's attitude does not reach it
  double attitude_timeout_s = 1.0;
  bool overlay = false;
  std::string telemetry_location;
  Updates updates = Updates::kOnChange;

  // The camera for a frame of this size.
  Intrinsics camera(int width, int height) const;
};

// The table of properties over ElementSettings (see property_table.hpp).
extern const PropertyTable<ElementSettings> kElementProperties;

}  // namespace turbinenav

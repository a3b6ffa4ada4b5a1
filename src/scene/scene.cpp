#include "turbinenav/scene/scene.hpp"

#include <algorithm>
#include <cmath>

namespace turbinenav {

Eigen::Vector3d TurbineSpec::rotor_axis() const {
  const double h = deg2rad(rotor_heading_deg);
  return {std::sin(h), std::cos(h), 0.0};
}

Eigen::Vector3d TurbineSpec::rotor_centre() const {
  return Eigen::Vector3d(base.x(), base.y(), tower_height + 0.5 * nacelle_height) +
         rotor_axis() * hub_offset;
}

double TurbineSpec::tower_radius_at(double z) const {
  const double f = std::clamp(z / tower_height, 0.0, 1.0);
  return 0.5 * (tower_base_diameter + (tower_top_diameter - tower_base_diameter) * f);
}

const char* to_string(Sky sky) {
  switch (sky) {
    case Sky::kClear:
      return "clear";
    case Sky::kCloudy:
      return "cloudy";
    case Sky::kOvercast:
      return "overcast";
  }
  return "?";
}

double GroundTruth::tower_axis_x_at(double y) const {
  const double dy = tower_base_px.y() - tower_top_px.y();
  if (!(std::abs(dy) > 1e-9)) return NAN;
  const double f = (y - tower_top_px.y()) / dy;
  return tower_top_px.x() + f * (tower_base_px.x() - tower_top_px.x());
}

}  // namespace turbinenav

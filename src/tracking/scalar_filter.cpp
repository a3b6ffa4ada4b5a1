#include "turbinenav/tracking/scalar_filter.hpp"

namespace turbinenav {

bool ScalarFilter::update(double time_s, double z, double sigma) {
  last_rejected_ = false;
  const bool usable = std::isfinite(z) && sigma > 0.0 && std::isfinite(sigma);
  if (initialised_ && (!(time_s >= time_s_) || time_s - last_measurement_s_ > params_.max_gap_s))
    initialised_ = false;
  if (!initialised_) {
    if (!usable) return false;
    value_ = z;
    variance_ = sigma * sigma;
    time_s_ = last_measurement_s_ = time_s;
    rejections_ = 0;
    initialised_ = true;
    return true;
  }
  const double q = params_.process_sigma_per_s;
  variance_ += q * q * (time_s - time_s_);
  time_s_ = time_s;
  if (!usable) return false;
  const double innovation = z - value_;
  const double spread = variance_ + sigma * sigma;
  if (innovation * innovation > params_.gate_sigma * params_.gate_sigma * spread) {
    last_rejected_ = true;
    if (++rejections_ >= params_.max_rejections) {
      value_ = z;
      variance_ = sigma * sigma;
      last_measurement_s_ = time_s;
      rejections_ = 0;
      return true;
    }
    return false;
  }
  const double gain = variance_ / spread;
  value_ += gain * innovation;
  variance_ *= 1.0 - gain;
  last_measurement_s_ = time_s;
  rejections_ = 0;
  return true;
}

}  // namespace turbinenav

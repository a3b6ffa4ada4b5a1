#include "turbinenav/vision/edges.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>

#include <opencv2/imgproc.hpp>

namespace turbinenav {

double median_gradient(const cv::Mat& dx, const cv::Mat& dy) {
  // A histogram, not a sort: constant memory and linear time.
  std::array<int, 1024> histogram{};
  int count = 0;
  const int step = std::max(1, std::min(dx.rows, dx.cols) / 64);
  for (int y = 0; y < dx.rows; y += step) {
    const auto* gx = dx.ptr<short>(y);
    const auto* gy = dy.ptr<short>(y);
    for (int x = 0; x < dx.cols; x += step) {
      const int m = std::min(1023, std::abs(gx[x]) + std::abs(gy[x]));
      ++histogram[m];
      ++count;
    }
  }
  int seen = 0;
  for (int m = 0; m < 1024; ++m) {
    seen += histogram[m];
    if (2 * seen >= count) return m;
  }
  return 0.0;
}

EdgeThresholds EdgeDetector::detect(const cv::Mat& grey, const EdgeParams& params, cv::Mat& edges) {
  CV_Assert(grey.type() == CV_8UC1);
  if (params.blur_sigma > 0.0) {
    cv::GaussianBlur(grey, smoothed_, cv::Size(0, 0), params.blur_sigma, params.blur_sigma,
                     cv::BORDER_REPLICATE);
  } else {
    grey.copyTo(smoothed_);
  }
  cv::Sobel(smoothed_, dx_, CV_16S, 1, 0, 3, 1.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(smoothed_, dy_, CV_16S, 0, 1, 3, 1.0, 0.0, cv::BORDER_REPLICATE);

  EdgeThresholds t{params.low, params.high};
  if (params.auto_thresholds) {
    t.high = std::max(params.auto_min_high, params.auto_noise_factor * median_gradient(dx_, dy_));
    t.low = params.low_ratio * t.high;
  }
  cv::Canny(dx_, dy_, edges, t.low, t.high, false);
  return t;
}

}  // namespace turbinenav

#include "turbinenav/vision/neutral_contrast.hpp"

#include <cstdlib>

#include <opencv2/imgproc.hpp>

namespace turbinenav {

void neutral_contrast(const cv::Mat& chroma, const NeutralContrastParams& params, cv::Mat& out) {
  if (chroma.empty() || chroma.type() != CV_8UC2) {
    out.release();
    return;
  }
  out.create(chroma.size(), CV_8UC1);
  for (int y = 0; y < chroma.rows; ++y) {
    const cv::Vec2b* c = chroma.ptr<cv::Vec2b>(y);
    unsigned char* o = out.ptr<unsigned char>(y);
    for (int x = 0; x < chroma.cols; ++x)
      o[x] = cv::saturate_cast<unsigned char>(params.gain *
                                              (std::abs(c[x][0] - 128) + std::abs(c[x][1] - 128)));
  }
  if (params.blur_sigma > 0.0)
    cv::GaussianBlur(out, out, cv::Size(0, 0), params.blur_sigma, params.blur_sigma,
                     cv::BORDER_REPLICATE);
}

}  // namespace turbinenav

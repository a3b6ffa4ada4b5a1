// The grey image the recognition runs on, taken from a video frame.
#pragma once

#include <cstddef>
#include <cstdint>

#include <opencv2/core.hpp>

namespace turbinenav {

enum class PixelFormat { kGray8, kI420, kNV12, kBGR, kRGB, kBGRx, kRGBx, kBGRA, kRGBA };

const char* to_string(PixelFormat format);
int bytes_per_pixel(PixelFormat format);  // of plane 0

// A grey view of a frame. GRAY8 and the luma plane of I420/NV12 are wrapped
// without a copy; packed RGB formats are converted once, into `scratch`, which
// is reused across calls. `plane0` must outlive the returned header.
cv::Mat grey_view(PixelFormat format, int width, int height, const std::uint8_t* plane0,
                  std::size_t stride0, cv::Mat& scratch);

}  // namespace turbinenav

// The grey image the recognition runs on, taken from a video frame.
#pragma once

#include <cstddef>
#include <cstdint>

#include <opencv2/core.hpp>

#include "turbinenav/video/pixel_format.hpp"

namespace turbinenav {

// A grey view of a frame. GRAY8 and the luma plane of I420/NV12 are wrapped
// without a copy; packed RGB formats are converted once, into `scratch`, which
// is reused across calls. `plane0` must outlive the returned header.
cv::Mat grey_view(PixelFormat format, int width, int height, const std::uint8_t* plane0,
                  std::size_t stride0, cv::Mat& scratch);

}  // namespace turbinenav

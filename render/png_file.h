// PNG output with fixed encoder parameters (same image, same bytes; OpenCV writes no time chunk).
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace hallway::render {

// Encodes a BGR image as PNG and writes it to path, whatever its extension. Returns an empty string
// on success, otherwise why it failed, naming the path.
std::string write_png(const cv::Mat& bgr, const std::string& path);

}  // namespace hallway::render

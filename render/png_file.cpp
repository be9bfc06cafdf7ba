#include "render/png_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <vector>

namespace hallway::render {

std::string write_png(const cv::Mat& bgr, const std::string& path) {
  std::vector<uchar> bytes;
  // Run-length strategy: figures are flat colour, so it encodes faster than the default for
  // slightly more bytes (docs/measured-notes.md).
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, 6, cv::IMWRITE_PNG_STRATEGY,
                                   cv::IMWRITE_PNG_STRATEGY_RLE};
  if (!cv::imencode(".png", bgr, bytes, params)) return "could not encode PNG for '" + path + "'";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    return "cannot open '" + path + "' for writing: " + std::strerror(errno);
  }
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (written && closed) return "";
  std::remove(path.c_str());  // no half-written PNG left behind
  return "cannot write '" + path + "': " + std::strerror(written ? errno : write_errno);
}

}  // namespace hallway::render

// SPDX-License-Identifier: BSD-3-Clause
// Photos for the Core tests, read with OpenCV.
#ifndef monocle_TestPhotos_h
#define monocle_TestPhotos_h

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <string>

namespace monocle
{
namespace testing
{
/// The photo as [0, 1] grey floats (empty if unreadable); `bottomUp` flips the rows to VTK's
/// order (row 0 at the bottom), as vtkPNGReader delivers them.
inline cv::Mat GreyPhoto(const std::string& path, bool bottomUp)
{
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty())
    return {};
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(grey, CV_32F, 1.0 / 255);
  if (bottomUp)
    cv::flip(grey, grey, 0);
  return grey;
}
} // namespace testing
} // namespace monocle

#endif

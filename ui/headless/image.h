#pragma once
// RGBA images for the screenshot tests: PNG in and out, and a tolerant comparison.
//   A pixel differs when any channel differs by more than `threshold` (0-255); two images match when the
//   fraction of differing pixels is at most `max_fraction`. The diff image shows the reference in grey
//   with the differing pixels in red.
#include <string>
#include <vector>

namespace snakesim::ui {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;  // top row first
  bool empty() const { return rgba.empty(); }
};

Image LoadPng(const std::string& path);                            // empty if missing or unreadable
std::string SavePng(const std::string& path, const Image& image);  // "" or an error

struct ImageDiff {
  bool same_size = false;
  long differing = 0;    // pixels over the threshold
  double fraction = 1.;  // differing / all
  int max_delta = 255;   // largest channel difference
  Image diff;
};

ImageDiff CompareImages(const Image& reference, const Image& actual, int threshold);

}  // namespace snakesim::ui

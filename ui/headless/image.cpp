#include "ui/headless/image.h"

#include <stb_image.h>

#include <algorithm>
#include <cstdlib>

#include "ui/screenshot.h"

namespace snakesim::ui {

Image LoadPng(const std::string& path) {
  Image im;
  int n = 0;
  unsigned char* px = stbi_load(path.c_str(), &im.width, &im.height, &n, 4);
  if (!px) return {};
  im.rgba.assign(px, px + static_cast<std::size_t>(im.width) * im.height * 4);
  stbi_image_free(px);
  return im;
}

std::string SavePng(const std::string& path, const Image& image) {
  return WritePng(path, image.rgba, image.width, image.height);
}

ImageDiff CompareImages(const Image& ref, const Image& act, int threshold) {
  ImageDiff d;
  d.same_size = ref.width == act.width && ref.height == act.height && !ref.empty() &&
                ref.rgba.size() == act.rgba.size();
  if (!d.same_size) return d;
  d.diff.width = ref.width;
  d.diff.height = ref.height;
  d.diff.rgba.resize(ref.rgba.size());
  d.max_delta = 0;
  for (std::size_t i = 0; i < ref.rgba.size(); i += 4) {
    int delta = 0;
    for (int c = 0; c < 3; ++c)
      delta = std::max(delta, std::abs(int(ref.rgba[i + c]) - int(act.rgba[i + c])));
    d.max_delta = std::max(d.max_delta, delta);
    const unsigned char grey =
        static_cast<unsigned char>((ref.rgba[i] * 3 + ref.rgba[i + 1] * 6 + ref.rgba[i + 2]) / 30 + 20);
    unsigned char* o = &d.diff.rgba[i];
    if (delta > threshold) {
      ++d.differing;
      o[0] = 255, o[1] = 0, o[2] = 0;
    } else {
      o[0] = o[1] = o[2] = grey;
    }
    o[3] = 255;
  }
  d.fraction = static_cast<double>(d.differing) / (static_cast<double>(ref.width) * ref.height);
  return d;
}

}  // namespace snakesim::ui

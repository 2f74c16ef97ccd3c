// voxflow_image_compare A.png B.png [--max-diff N] [--max-fraction F] [--mean M]
// voxflow_image_compare --size A.png
// voxflow_image_compare --count A.png R G B [--chroma T] [--region X0 Y0 X1 Y1]
//
// --count prints how many pixels (in the region, x0 <= x < x1 from the top
// left) have the hue of the colour R G B (0..255): their chromaticity
// r/(r+g+b), g/(r+g+b) within T (default 0.02) of its, and not near black.
// Shading scales a surface's colour and keeps its chromaticity, so this
// finds a label's colour in a lit rendering as well as in a flat one.
//
// Compares two PNGs channel by channel (8-bit). They match when both have the
// same size, at most a fraction F (default 0.002) of the pixels differ by
// more than N (default 8) in any channel, and the mean absolute difference is
// at most M (default 1.0). Prints the numbers; exits 0 on a match, 1 otherwise.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include "voxflow/data/image.h"

namespace {

int countHue(int argc, char** argv) {
  if (argc < 6) {
    std::cerr << "usage: voxflow_image_compare --count A.png R G B [--chroma T] [--region X0 Y0 X1 Y1]\n";
    return 2;
  }
  const auto img = voxflow::readPng(argv[2]);
  const double r = std::atof(argv[3]), g = std::atof(argv[4]), b = std::atof(argv[5]);
  double chroma = 0.02;
  int x0 = 0, y0 = 0, x1 = img.width(), y1 = img.height();
  for (int i = 6; i < argc; ++i) {
    const std::string o = argv[i];
    if (o == "--chroma" && i + 1 < argc) chroma = std::atof(argv[++i]);
    else if (o == "--region" && i + 4 < argc) {
      x0 = std::atoi(argv[i + 1]), y0 = std::atoi(argv[i + 2]), x1 = std::atoi(argv[i + 3]), y1 = std::atoi(argv[i + 4]);
      i += 4;
    } else {
      std::cerr << "unknown or incomplete option " << o << "\n";
      return 2;
    }
  }
  if (r + g + b <= 0.0) {
    std::cerr << "the colour " << r << " " << g << " " << b << " is black: it has no hue\n";
    return 2;
  }
  x0 = std::clamp(x0, 0, img.width()), x1 = std::clamp(x1, 0, img.width());
  y0 = std::clamp(y0, 0, img.height()), y1 = std::clamp(y1, 0, img.height());
  const auto px = img.rgba8();
  const double cr = r / (r + g + b), cg = g / (r + g + b);
  std::size_t count = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = &px[(static_cast<std::size_t>(y) * img.width() + x) * 4];
      const double sum = double(p[0]) + p[1] + p[2];
      if (sum < 60.0) continue;  // too dark for its hue to mean anything
      if (std::abs(p[0] / sum - cr) <= chroma && std::abs(p[1] / sum - cg) <= chroma) ++count;
    }
  std::cout << count << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc >= 2 && std::string(argv[1]) == "--count") return countHue(argc, argv);
    if (argc == 3 && std::string(argv[1]) == "--size") {
      const auto img = voxflow::readPng(argv[2]);
      std::cout << img.width() << " " << img.height() << "\n";
      return 0;
    }
    if (argc < 3) {
      std::cerr << "usage: voxflow_image_compare A.png B.png [--max-diff N] [--max-fraction F] [--mean M]\n";
      return 2;
    }
    int maxDiff = 8;
    double maxFraction = 0.002, maxMean = 1.0;
    for (int i = 3; i + 1 < argc; i += 2) {
      const std::string o = argv[i];
      if (o == "--max-diff") maxDiff = std::atoi(argv[i + 1]);
      else if (o == "--max-fraction") maxFraction = std::atof(argv[i + 1]);
      else if (o == "--mean") maxMean = std::atof(argv[i + 1]);
      else {
        std::cerr << "unknown option " << o << "\n";
        return 2;
      }
    }
    const auto a = voxflow::readPng(argv[1]), b = voxflow::readPng(argv[2]);
    if (a.size() != b.size()) {
      std::cout << "sizes differ: " << a.width() << "x" << a.height() << " and " << b.width() << "x" << b.height()
                << "\n";
      return 1;
    }
    const auto pa = a.rgba8(), pb = b.rgba8();
    std::size_t over = 0;
    double sum = 0.0;
    int worst = 0;
    for (std::size_t i = 0; i < pa.size(); i += 4) {
      int d = 0;
      for (int c = 0; c < 4; ++c) {
        const int x = std::abs(int(pa[i + c]) - int(pb[i + c]));
        d = std::max(d, x);
        sum += x;
      }
      worst = std::max(worst, d);
      if (d > maxDiff) ++over;
    }
    const double pixels = static_cast<double>(pa.size() / 4);
    const double fraction = over / pixels, mean = sum / pa.size();
    std::cout << a.width() << "x" << a.height() << ": largest difference " << worst << ", " << over
              << " pixel(s) (" << fraction * 100.0 << "%) differ by more than " << maxDiff
              << ", mean absolute difference " << mean << "\n";
    return (fraction <= maxFraction && mean <= maxMean) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "voxflow_image_compare: " << e.what() << "\n";
    return 2;
  }
}

// voxflow_image_compare A.png B.png [--max-diff N] [--max-fraction F] [--mean M]
// voxflow_image_compare --size A.png
//
// Compares two PNGs channel by channel (8-bit). They match when both have the
// same size, at most a fraction F (default 0.002) of the pixels differ by
// more than N (default 8) in any channel, and the mean absolute difference is
// at most M (default 1.0). Prints the numbers; exits 0 on a match, 1 otherwise.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include "voxflow/data/image.h"

int main(int argc, char** argv) {
  try {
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

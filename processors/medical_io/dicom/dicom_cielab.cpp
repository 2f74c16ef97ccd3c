#include "medical_io/dicom/dicom_cielab.h"

#include <algorithm>
#include <cmath>

namespace voxflow {
namespace {

constexpr double kWhiteX = 0.950456, kWhiteY = 1.0, kWhiteZ = 1.088754;  // D65

// CIE's inverse of f(t) = t^(1/3) above (6/29)^3 and its linear part below.
double inverseF(double t) {
  constexpr double delta = 6.0 / 29.0;
  return t > delta ? t * t * t : 3.0 * delta * delta * (t - 4.0 / 29.0);
}

// sRGB's transfer function (IEC 61966-2-1): linear light -> encoded value.
double encode(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

}  // namespace

glm::dvec3 dicomLabToLab(std::uint16_t l, std::uint16_t a, std::uint16_t b) {
  return {l * 100.0 / 65535.0, a * 255.0 / 65535.0 - 128.0, b * 255.0 / 65535.0 - 128.0};
}

glm::dvec3 labToSrgb(const glm::dvec3& lab) {
  const double fy = (lab.x + 16.0) / 116.0;
  const double fx = fy + lab.y / 500.0;
  const double fz = fy - lab.z / 200.0;
  const double x = kWhiteX * inverseF(fx), y = kWhiteY * inverseF(fy), z = kWhiteZ * inverseF(fz);
  // XYZ -> linear sRGB (IEC 61966-2-1's matrix for D65 primaries).
  const double r = 3.2404542 * x - 1.5371385 * y - 0.4985314 * z;
  const double g = -0.9692660 * x + 1.8760108 * y + 0.0415560 * z;
  const double bl = 0.0556434 * x - 0.2040259 * y + 1.0572252 * z;
  return {encode(r), encode(g), encode(bl)};
}

glm::vec3 dicomLabToSrgb(std::uint16_t l, std::uint16_t a, std::uint16_t b) {
  return glm::vec3(labToSrgb(dicomLabToLab(l, a, b)));
}

}  // namespace voxflow

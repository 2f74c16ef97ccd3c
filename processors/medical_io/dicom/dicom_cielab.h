#pragma once
// DICOM's colours of segments (Recommended Display CIELab Value, PS3.3
// C.10.7.1.1) as the sRGB a LabelTable holds. DICOM scales L* 0..100 and
// a*, b* -128..127 onto 0..65535; the CIELab values are relative to the D65
// white (X 0.950456, Y 1, Z 1.088754), as DCMTK's dcmiod and the viewers
// that show SEG colours (Slicer through dcmqi, OHIF) take them, so a colour
// written by one of them reads back as it was chosen.
#include <cstdint>

#include <glm/glm.hpp>

namespace voxflow {

// The DICOM-scaled L*, a*, b* in CIELab units (L* 0..100, a*, b* -128..127).
glm::dvec3 dicomLabToLab(std::uint16_t l, std::uint16_t a, std::uint16_t b);

// CIELab (D65) -> sRGB in [0, 1] (gamma-encoded, as 0..255 triplets / 255),
// out-of-gamut colours clamped to the cube.
glm::dvec3 labToSrgb(const glm::dvec3& lab);

// Both steps: a segment's colour.
glm::vec3 dicomLabToSrgb(std::uint16_t l, std::uint16_t a, std::uint16_t b);

}  // namespace voxflow

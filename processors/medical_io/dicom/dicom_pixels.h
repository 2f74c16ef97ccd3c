#pragma once
// How stored DICOM pixels become a Volume's voxels: Rescale Slope/Intercept
// applied, and integers kept as integers where the rescaled range of the
// stored bits fits a Volume type (uint8, int16, uint16), else float32. One
// place for the slice series and the multi-frame reader.
#include <cstddef>
#include <string>
#include <vector>

#include "voxflow/data/voxel_type.h"

namespace voxflow {

struct DicomPixelFormat {
  int bitsAllocated = 16, bitsStored = 16;
  bool isSigned = false;
  std::string storedName() const;  // "int16", "uint8", ...
};

struct DicomRescale {
  double slope = 1.0, intercept = 0.0;
  bool operator==(const DicomRescale&) const = default;
};

// The output type for pixels of `format` under `rescales` (one per slice or
// frame): an integer type only when all rescales are one and integral.
VoxelType dicomVoxelType(const DicomPixelFormat& format, const std::vector<DicomRescale>& rescales);

// `count` stored values at `stored` (bitsAllocated/8 bytes each, in the
// machine's byte order), rescaled into `out` as `type`. `out` may be
// `stored` itself when the type is as wide as the stored values (the
// series reader copies native pixels into the volume and rescales them
// there).
void rescalePixels(const char* stored, std::size_t count, const DicomPixelFormat& format, DicomRescale rescale,
                   VoxelType type, std::byte* out);

}  // namespace voxflow

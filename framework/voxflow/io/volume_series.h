#pragma once
// A time series made of one file per step: a numbered pattern
// ("heart_%02d.nii": printf-style %d, %0Nd; numbering starts at 0 or 1 and
// runs while files exist) or an explicit list, in the order given. Every
// step must share one grid (dimensions, voxel type, spacing, placement);
// the first file that does not is named with what differs.
#include <filesystem>
#include <vector>

#include "voxflow/io/volume_reader_registry.h"

namespace voxflow {

// Whether the file name holds a number pattern (and so is not a file name).
bool isNumberedPattern(const std::filesystem::path& path);
// The existing files of the pattern, in order. Throws when there are none.
std::vector<std::filesystem::path> expandNumberedPattern(const std::filesystem::path& pattern);

// Reads every file and joins their steps; a file of several steps adds them
// all. Times: each file's own times, offset so that file n starts one step
// (the first file's step, or 1) after the last step of file n-1.
VolumeSequence loadVolumeSeries(const VolumeReaderRegistry& readers, const std::vector<std::filesystem::path>& files,
                                const VolumeReadOptions& options = {});

}  // namespace voxflow

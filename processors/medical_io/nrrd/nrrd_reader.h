#pragma once
// Reading NRRD files (.nrrd with the data attached, .nhdr with a detached
// data file) and 3D Slicer segmentations (.seg.nrrd, slicer_segmentation.h).
//
// Why a parser of our own and not teem (libteem-dev, the reference NRRD
// library): teem reads its header with unbounded line reads and allocates
// what the header claims before it knows the file holds it, and it prints
// to stderr; Voxflow hardens every input (bounded lines and header,
// sizes checked against the file and the allocation limit before anything
// is allocated, a gzip buffer that grows only as data arrives, detached
// data files confined to the header's folder by referenced_file.h) and
// already has every piece of that (header_lines.h, gzip_reader.h,
// size_limits.h). The subset of NRRD that medical files use is small:
// the parser is nrrd_header.cpp.
//
// What is read, and how:
//  - Encodings raw and gzip (any other is refused with its name), either
//    byte order, `line skip` and `byte skip` (-1: the data ends the file).
//  - Types uint8, int16, uint16, float as they are; int8 as int16 (exact);
//    int32, uint32, int64, uint64 as uint16 or int16 when every value fits,
//    else as uint32 when every value is 0..2^32-1 (labels beyond 16 bits),
//    else refused (large integers would change as float32); double as
//    float32 (as the NIfTI reader does). For those value-dependent types,
//    and for a multi-layer segmentation read without a chosen layer (merged
//    when its layers do not overlap, else a label map of several layers),
//    describe() reads the voxels too.
//  - Geometry: `space directions` (each axis's step, the spacing in its
//    length) and `space origin` are the index-to-space affine of the voxel
//    centres; RAS and LAS are turned into Voxflow's LPS (x and y, or y,
//    negated), LPS is kept, and spaces without patient meaning
//    (scanner-xyz, 3D-right-handed, 3D-left-handed) are taken as they are
//    and say so in `coordinates`. Without space directions, `spacings`
//    give the spacing (NaN or missing: 1) and Volume's default placement.
//  - 3D files are one volume. 4D: a first axis without a space direction
//    (kind list, vector, RGB-color, ...: anything but domain, space, time)
//    of size 1..8 is the channels of one multi-channel volume (NRRD's
//    order is Volume's interleaved order); a last axis without a space
//    direction (kind time or domain) is the time steps of a sequence, at
//    times axis-min + t * spacing (0, 1, 2, ... without them). Without
//    space directions the kinds decide; with neither, a 4D file is refused.
//    3D Slicer's volume sequences (.seq.nrrd) name their frame axis with
//    the key "axis 0 index type" (or axis 3): that axis is time steps, at
//    the numeric "index values" where there is one per frame, even when it
//    is the first axis of kind list (it is then de-interleaved).
//  - Segmentations: see slicer_segmentation.h for layers; the result is a
//    label map with the segments' table.
//  - Not read, each a clear error: dimension other than 3 and 4, 4D with
//    both channels and time, spaces with time, multi-file data, block type.
#include "voxflow/io/volume_reader.h"

namespace voxflow {

class NrrdReader final : public VolumeReader {
 public:
  const VolumeReaderInfo& info() const override;
  bool recognizes(std::span<const unsigned char> head) const override;
  nlohmann::json describe(const std::filesystem::path& path, const VolumeReadOptions& options) const override;
  VolumeSequence read(const std::filesystem::path& path, const VolumeReadOptions& options) const override;
};

}  // namespace voxflow

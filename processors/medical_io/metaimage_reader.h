#pragma once
// MetaImage (ITK's .mhd header + raw/.zraw data file, or one .mha file with
// the data after the header: ElementDataFile = LOCAL).
//
// Read: NDims 3 or 4 (the 4th dimension becomes time steps), DimSize,
// ElementSpacing (ElementSize as fallback), ElementType MET_UCHAR /
// MET_SHORT / MET_USHORT / MET_FLOAT, ElementByteOrderMSB or
// BinaryDataByteOrderMSB, HeaderSize (bytes to skip in the data file; -1:
// the data is at the end of the file), CompressedData (zlib, inflated to
// exactly the size the header claims), Offset/Position/Origin and
// TransformMatrix/Rotation/Orientation (row a = the direction of axis a) into
// the model-to-world transform: ITK's world, which is LPS like Voxflow's.
// Refused with a message: other element types, several channels, LIST or
// pattern data files.
#include "voxflow/io/volume_reader.h"
#include "voxflow/io/raw_reader.h"

namespace voxflow {

struct MetaImageHeader {
  RawVolumeDescription description;  // headerOffset: where the voxels start in dataFile
  std::filesystem::path dataFile;
  bool compressed = false;
  std::string elementType;            // "MET_SHORT", ...
};

// Parses and checks the header. Throws std::runtime_error naming the file.
MetaImageHeader readMetaImageHeader(const std::filesystem::path& path);

class MetaImageReader final : public VolumeReader {
 public:
  const VolumeReaderInfo& info() const override;
  bool recognizes(std::span<const unsigned char> head) const override;
  nlohmann::json describe(const std::filesystem::path& path, const VolumeReadOptions& options) const override;
  VolumeSequence read(const std::filesystem::path& path, const VolumeReadOptions& options) const override;
};

}  // namespace voxflow

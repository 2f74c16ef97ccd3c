#pragma once
// The JSON form of a RawVolumeDescription: a small "voxflow-raw" file next to
// a headerless voxel file, so that raw data (the CT head's matrix.dat) can be
// opened by name like any other volume file:
//
//   {"format": "voxflow-raw", "file": "matrix.dat",
//    "dimensions": [256, 256, 108], "voxel_type": "int16",
//    "spacing": [0.957, 0.957, 1.5], "big_endian": false,
//    "header_offset": 0, "timesteps": 1}
//
// "file" is relative to the JSON file; spacing, big_endian, header_offset and
// timesteps are optional (defaults of RawVolumeDescription).
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "voxflow/io/raw_reader.h"

namespace voxflow {

struct RawVolumeFile {
  std::filesystem::path dataFile;  // resolved against the JSON file's folder
  RawVolumeDescription description;
};

// Throws std::runtime_error listing every problem, each prefixed by `where`.
RawVolumeDescription rawDescriptionFromJson(const nlohmann::json& j, const std::string& where);
nlohmann::json rawDescriptionToJson(const RawVolumeDescription& d, const std::string& dataFile);

// Reads a voxflow-raw JSON file. Throws std::runtime_error naming the file.
RawVolumeFile readRawDescriptionFile(const std::filesystem::path& jsonPath);

}  // namespace voxflow

#include "medical_io/raw_description_json.h"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "voxflow/io/referenced_file.h"
#include "voxflow/io/json_parse.h"
#include "voxflow/io/regular_file.h"

namespace voxflow {
namespace {

std::string joinProblems(const std::string& where, const std::vector<std::string>& problems) {
  std::string text;
  for (const auto& p : problems) text += (text.empty() ? "" : "\n") + where + ": " + p;
  return text;
}

}  // namespace

RawVolumeDescription rawDescriptionFromJson(const nlohmann::json& j, const std::string& where) {
  // Collect every problem before failing: a user fixing the file by hand
  // should see all of them at once.
  std::vector<std::string> problems;
  RawVolumeDescription d;
  if (!j.is_object()) throw std::runtime_error(where + ": a raw description must be a JSON object");
  if (j.value("format", std::string()) != "voxflow-raw") {
    problems.push_back("\"format\" must be \"voxflow-raw\"");
  }
  const auto vec3 = [&](const char* key, bool integral, bool required) -> std::optional<glm::dvec3> {
    if (!j.contains(key)) {
      if (required) problems.push_back(std::string("\"") + key + "\" is missing");
      return std::nullopt;
    }
    const auto& a = j[key];
    bool ok = a.is_array() && a.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) ok = integral ? a[i].is_number_integer() : a[i].is_number();
    for (std::size_t i = 0; ok && i < 3; ++i) ok = a[i].get<double>() > 0.0 && std::isfinite(a[i].get<double>());
    // Integers that do not fit an int would wrap (4294967312 -> 16); floats
    // beyond 1e30 make an infinite extent.
    for (std::size_t i = 0; ok && i < 3; ++i)
      ok = integral ? (a[i].is_number_unsigned() || a[i].get<long long>() > 0) &&
                          a[i].get<double>() <= static_cast<double>(std::numeric_limits<int>::max())
                    : a[i].get<double>() <= 1e30 && a[i].get<double>() >= 1e-30;
    if (!ok) {
      problems.push_back(std::string("\"") + key + "\" must be an array of 3 positive " +
                         (integral ? "integers up to 2147483647" : "finite numbers") + ", not " + a.dump());
      return std::nullopt;
    }
    return glm::dvec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
  };
  if (auto dims = vec3("dimensions", true, true)) d.dims = glm::ivec3(*dims);
  if (auto spacing = vec3("spacing", false, false)) d.spacing = glm::vec3(*spacing);
  if (!j.contains("voxel_type") || !j["voxel_type"].is_string()) {
    problems.push_back("\"voxel_type\" is missing (one of uint8, int16, uint16, float32, uint32)");
  } else if (auto t = voxelTypeFromName(j["voxel_type"].get<std::string>())) {
    d.voxelType = *t;
  } else {
    problems.push_back("\"voxel_type\" \"" + j["voxel_type"].get<std::string>() +
                       "\" is not one of uint8, int16, uint16, float32, uint32");
  }
  if (j.contains("big_endian")) {
    if (j["big_endian"].is_boolean()) d.bigEndian = j["big_endian"].get<bool>();
    else problems.push_back("\"big_endian\" must be true or false");
  }
  if (j.contains("header_offset")) {
    if (j["header_offset"].is_number_unsigned() || (j["header_offset"].is_number_integer() && j["header_offset"].get<long long>() >= 0))
      d.headerOffset = j["header_offset"].get<std::uint64_t>();
    else
      problems.push_back("\"header_offset\" must be a non-negative integer");
  }
  if (j.contains("timesteps")) {
    if (j["timesteps"].is_number_integer() && j["timesteps"].get<long long>() >= 1 &&
        j["timesteps"].get<long long>() <= 1000000) {
      d.timesteps = j["timesteps"].get<int>();
    } else {
      problems.push_back("\"timesteps\" must be a positive integer");
    }
  }
  if (!problems.empty()) throw std::runtime_error(joinProblems(where, problems));
  return d;
}

nlohmann::json rawDescriptionToJson(const RawVolumeDescription& d, const std::string& dataFile) {
  return {{"format", "voxflow-raw"},
          {"file", dataFile},
          {"dimensions", {d.dims.x, d.dims.y, d.dims.z}},
          {"voxel_type", voxelTypeName(d.voxelType)},
          {"spacing", {d.spacing.x, d.spacing.y, d.spacing.z}},
          {"big_endian", d.bigEndian},
          {"header_offset", d.headerOffset},
          {"timesteps", d.timesteps}};
}

RawVolumeFile readRawDescriptionFile(const std::filesystem::path& jsonPath) {
  const std::string where = jsonPath.string();
  // Bounded like every text from outside (regular_file.h, json_parse.h).
  nlohmann::json j = parseJsonOrDiscarded(readRegularFile(jsonPath, "raw description", std::size_t(1) << 20));
  if (j.is_discarded()) throw std::runtime_error(where + ": not valid JSON (or nested deeper than " +
                                                 std::to_string(kMaxJsonDepth) + " levels)");
  RawVolumeFile file;
  std::vector<std::string> problems;
  try {
    file.description = rawDescriptionFromJson(j, where);
  } catch (const std::runtime_error& e) {
    problems.push_back(e.what());
  }
  if (j.is_object() && j.contains("file") && j["file"].is_string() && !j["file"].get<std::string>().empty()) {
    try {
      file.dataFile = io::referencedFile(jsonPath, j["file"].get<std::string>(), "\"file\"");
    } catch (const std::runtime_error& e) {
      problems.push_back(e.what());
    }
  } else {
    problems.push_back(where + ": \"file\" (the raw data file, relative to this one) is missing");
  }
  if (!problems.empty()) {
    std::string text;
    for (const auto& p : problems) text += (text.empty() ? "" : "\n") + p;
    throw std::runtime_error(text);
  }
  return file;
}

}  // namespace voxflow

// The colour DICOM peer check: every colour file of pydicom's test data
// that pydicom decodes (its own decoders, Pillow for JPEG) read by Voxflow
// with the same samples, pydicom's YBR converted with its
// convert_color_space. pydicom_colour_reference.py writes pydicom's RGB
// beside a manifest; this test reads each file alone in a folder (Voxflow
// reads a file's whole series) and compares every sample.
//
// Tolerances, measured: lossless files (native, RLE, JPEG 2000 lossless)
// are the same to the level. JPEG baseline goes through two decoders, IJG
// libjpeg in GDCM and libjpeg-turbo in Pillow, whose inverse DCT and
// chroma upsampling differ: up to kJpegTolerance levels (the largest
// difference seen is printed; with Debian 12's GDCM and Pillow it is 0:
// both link libjpeg-turbo). The 32-bit RGB files (SC_rgb_rle_32bit*) are
// refused by design (no Volume type holds 32-bit colour), and so is a file
// the pre-scan finds damaged, each with a message naming the file; anything
// else refused fails the test. SC_rgb_jpeg_lossy_gdcm.dcm is labelled RGB
// but its JPEG stream is YCbCr: Voxflow converts it (dicom_colour.h), and
// the reference converts pydicom 2.3's unconverted samples by the same rule.
//
// Skipped, saying so, where python3-pydicom is not installed (the Python
// side of the peer check, tests/python/test_peers.py, compares what the
// Python module shows).
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "medical_io/tests/unit/read_with_module.h"
#include "temp_dir_test.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;

constexpr double kJpegTolerance = 8.0;
constexpr const char* kJpegBaseline = "1.2.840.10008.1.2.4.50";

class DicomColourPeers : public test::TempDirTest {};

TEST_F(DicomColourPeers, EveryColourFilePydicomDecodesIsReadWithTheSameSamples) {
  const fs::path script = fs::path(VOXFLOW_SOURCE_DIR) / "processors/medical_io/tests/unit/pydicom_colour_reference.py";
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const fs::path out = dir_ / "pydicom";
  const int rc = std::system((python + " '" + script.string() + "' '" + out.string() + "'").c_str());
  if (WIFEXITED(rc) && WEXITSTATUS(rc) == 77) GTEST_SKIP() << "python3-pydicom is not installed";
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << "pydicom_colour_reference.py failed";
  std::ifstream manifestFile(out / "manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(manifestFile);
  int same = 0, refused = 0;
  double worstJpeg = 0.0;
  for (const auto& e : manifest) {
    const std::string name = e["name"];
    const fs::path folder = dir_ / ("file_" + std::to_string(same + refused));
    fs::create_directory(folder);
    const fs::path file = folder / name;
    fs::copy_file(e["path"].get<std::string>(), file);
    std::optional<VolumeSequence> read;
    try {
      read = loadVolumeFile(file);
    } catch (const std::exception& ex) {
      const std::string why = ex.what();
      ++refused;
      std::cout << "refused " << name << ": " << why << "\n";
      EXPECT_NE(why.find(name), std::string::npos) << why;
      // By design: 32-bit colour, and files the pre-scan finds damaged
      // (SC_rgb_jpeg.dcm: an implicit VR data set under an explicit VR
      // transfer syntax, which GDCM reads by guessing; greyscale files
      // alike are refused, tests/python/test_peers.py).
      EXPECT_TRUE(e["bytes"] == 4 || why.find("the file is damaged") != std::string::npos)
          << name << " is refused: " << why;
      continue;
    }
    const VolumeSequence& seq = *read;
    const int frames = e["frames"], rows = e["rows"], columns = e["columns"], bytes = e["bytes"];
    std::ifstream rawFile(e["raw"].get<std::string>(), std::ios::binary);
    const std::vector<char> raw((std::istreambuf_iterator<char>(rawFile)), std::istreambuf_iterator<char>());
    ASSERT_EQ(seq.size(), static_cast<std::size_t>(frames)) << name;
    const bool jpeg = e["transfer_syntax"] == kJpegBaseline;
    double worst = 0.0;
    for (int f = 0; f < frames; ++f) {
      const Volume& v = *seq.step(static_cast<std::size_t>(f));
      ASSERT_EQ(v.channels(), 3) << name;
      ASSERT_EQ(v.dimensions(), glm::ivec3(columns, rows, 1)) << name;
      for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i)
          for (int c = 0; c < 3; ++c) {
            const std::size_t at = ((static_cast<std::size_t>(f) * rows + j) * columns + i) * 3 + c;
            double want = 0.0;
            if (bytes == 1) want = static_cast<unsigned char>(raw[at]);
            else {
              std::uint16_t w;
              std::memcpy(&w, raw.data() + at * 2, 2);
              want = w;
            }
            worst = std::max(worst, std::fabs(v.valueAt(i, j, 0, c) - want));
          }
    }
    std::cout << (worst == 0.0 ? "same " : "within " + std::to_string(worst) + " levels: ") << name << " ("
              << e["photometric"].get<std::string>() << ", " << e["transfer_syntax"].get<std::string>() << ")\n";
    if (jpeg) worstJpeg = std::max(worstJpeg, worst);
    EXPECT_LE(worst, jpeg ? kJpegTolerance : 0.0) << name;
    ++same;
  }
  std::cout << "pydicom colour: " << same << " read the same, " << refused << " refused; JPEG baseline within "
            << worstJpeg << " levels\n";
  EXPECT_GE(same, 20) << "pydicom 2.3 with Pillow decodes 24 colour files, 2 of them 32-bit";
}

}  // namespace
}  // namespace voxflow

// MetaImage (.mhd + raw, .mhd + .zraw, .mha) and Voreen .dat (+ raw, with
// time steps) written here byte by byte from their specifications, read back
// through the registry: identical voxels, geometry and placement; and their
// bad headers as clear errors naming the file.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "temp_dir_test.h"
#include "medical_io/metaimage_reader.h"
#include "voxflow/io/volume_file.h"
#include "medical_io/voreen_dat_reader.h"

namespace voxflow {
namespace {

std::string int16Bytes(const std::vector<std::int16_t>& v, bool bigEndian = false) {
  std::string out;
  for (std::int16_t x : v) {
    const auto u = static_cast<std::uint16_t>(x);
    const char lo = static_cast<char>(u & 0xff), hi = static_cast<char>(u >> 8);
    out += bigEndian ? std::string{hi, lo} : std::string{lo, hi};
  }
  return out;
}

std::vector<std::int16_t> ramp(int n) {
  std::vector<std::int16_t> v(n);
  for (int i = 0; i < n; ++i) v[i] = static_cast<std::int16_t>(i * 37 - 900);
  return v;
}

// gzip's output (the inflater takes zlib and gzip streams alike), through
// the gzip command so that this test needs no zlib of its own.
std::string compressed(const std::filesystem::path& dir, const std::string& data) {
  const auto plain = dir / "to-compress";
  std::ofstream(plain, std::ios::binary) << data;
  if (std::system(("gzip -9 -f '" + plain.string() + "'").c_str()) != 0) return {};
  std::ifstream in(plain.string() + ".gz", std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class FormatFiles : public voxflow::test::TempDirTest {
 protected:
  std::string errorOf(const std::filesystem::path& p) {
    try {
      loadVolumeFile(p);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "<no error>";
  }
  void expectRamp(const VolumeSequence& seq, glm::ivec3 dims, int step = 0, int offset = 0) {
    const auto v = seq.step(step);
    ASSERT_EQ(v->dimensions(), dims);
    ASSERT_EQ(v->voxelType(), VoxelType::Int16);
    const auto values = ramp(offset + dims.x * dims.y * dims.z);
    for (int z = 0; z < dims.z; ++z)
      for (int y = 0; y < dims.y; ++y)
        for (int x = 0; x < dims.x; ++x)
          ASSERT_EQ(v->valueAt(x, y, z), values[offset + (z * dims.y + y) * dims.x + x]) << x << "," << y << "," << z;
  }
};

const char* kMhd = "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 0.5 0.75 2\n"
                   "Offset = 10 -20 30\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\n"
                   "ElementType = MET_SHORT\nElementByteOrderMSB = False\n";

TEST_F(FormatFiles, MetaImageWithRawDataAndPlacement) {
  write("ct.raw", int16Bytes(ramp(24)));
  const auto path = write("ct.mhd", std::string(kMhd) + "ElementDataFile = ct.raw\n");
  const VolumeSequence seq = loadVolumeFile(path);
  expectRamp(seq, {4, 3, 2});
  const auto v = seq.step(0);
  EXPECT_EQ(v->spacing(), glm::vec3(0.5f, 0.75f, 2.0f));
  // Voxel (i, j, k) at Offset + i*0.5*(0,1,0) + j*0.75*(-1,0,0) + k*2*(0,0,1).
  const glm::vec3 p(v->modelToWorld() * glm::vec4((3 + 0.5f) / 4, (2 + 0.5f) / 3, (1 + 0.5f) / 2, 1.0f));
  EXPECT_NEAR(p.x, 10 - 2 * 0.75, 1e-4);
  EXPECT_NEAR(p.y, -20 + 3 * 0.5, 1e-4);
  EXPECT_NEAR(p.z, 30 + 2, 1e-4);
  const auto j = describeVolumeFile(path, {}, false);
  EXPECT_EQ(j["format"], "metaimage");
  EXPECT_EQ(j["stored_type"], "MET_SHORT");
}

TEST_F(FormatFiles, MetaImageCompressedAndLocalAndBigEndian) {
  write("z.zraw", compressed(dir_, int16Bytes(ramp(24))));
  expectRamp(loadVolumeFile(write("z.mhd", std::string(kMhd) + "CompressedData = True\nElementDataFile = z.zraw\n")),
             {4, 3, 2});
  expectRamp(loadVolumeFile(write("one.mha", "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\n"
                                             "ElementType = MET_SHORT\nBinaryDataByteOrderMSB = True\n"
                                             "ElementDataFile = LOCAL\n" + int16Bytes(ramp(24), true))),
             {4, 3, 2});
  // 4D: the fourth dimension is time, its spacing the step.
  const auto seq = loadVolumeFile(write("t.mha", "NDims = 4\nDimSize = 2 2 2 3\nElementSpacing = 1 1 1 0.5\n"
                                                 "ElementType = MET_SHORT\nElementDataFile = LOCAL\n" +
                                                 int16Bytes(ramp(24))));
  ASSERT_EQ(seq.size(), 3u);
  EXPECT_DOUBLE_EQ(seq.time(2), 1.0);
  expectRamp(seq, {2, 2, 2}, 2, 16);
}

TEST_F(FormatFiles, MetaImageBadHeadersAreClearErrors) {
  write("d.raw", int16Bytes(ramp(24)));
  const auto m = [&](const std::string& name, const std::string& header) {
    return errorOf(write(name, header + "ElementDataFile = d.raw\n"));
  };
  EXPECT_NE(m("type.mhd", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_DOUBLE\n").find("MET_DOUBLE"), std::string::npos);
  EXPECT_NE(m("dims.mhd", "NDims = 3\nDimSize = 4 -3 2\nElementType = MET_SHORT\n").find("DimSize"), std::string::npos);
  EXPECT_NE(m("nd.mhd", "NDims = 2\nDimSize = 4 3\nElementType = MET_SHORT\n").find("NDims"), std::string::npos);
  EXPECT_NE(m("sp.mhd", "NDims = 3\nDimSize = 4 3 2\nElementSpacing = 1 0 1\nElementType = MET_SHORT\n").find("ElementSpacing"),
            std::string::npos);
  const std::string big = m("big.mhd", "NDims = 3\nDimSize = 40 30 20\nElementType = MET_SHORT\n");
  EXPECT_NE(big.find("d.raw"), std::string::npos) << big;
  EXPECT_NE(big.find("40x30x20"), std::string::npos) << big;
  write("cut.zraw", compressed(dir_, int16Bytes(ramp(24))).substr(0, 20));
  const std::string cut = errorOf(write("cut.mhd", std::string(kMhd) + "CompressedData = True\nElementDataFile = cut.zraw\n"));
  EXPECT_NE(cut.find("cut.zraw"), std::string::npos) << cut;
  EXPECT_NE(errorOf(write("text.mhd", "hello\n")).find("text.mhd"), std::string::npos);
}

TEST_F(FormatFiles, VoreenDatWithTimeStepsAndSidecarRaw) {
  const auto all = ramp(48);
  write("t0.raw", int16Bytes(std::vector<std::int16_t>(all.begin(), all.begin() + 24)));
  write("t1.raw", int16Bytes(std::vector<std::int16_t>(all.begin() + 24, all.end())));
  const auto path = write("heart.dat",
                          "ObjectFileName: t0.raw\nTimeStep: 0\nObjectFileName: t1.raw\nTimeStep: 0.25\n"
                          "TaggedFileName: ---\nResolution: 4 3 2\nSliceThickness: 0.5 0.5 1.5\nFormat: SHORT\n"
                          "NbrTags: 0\nObjectType: TEXTURE_VOLUME_OBJECT\nObjectModel: I\nGridType: EQUIDISTANT\n");
  const VolumeSequence seq = loadVolumeFile(path);
  ASSERT_EQ(seq.size(), 2u);
  EXPECT_DOUBLE_EQ(seq.time(1), 0.25);
  expectRamp(seq, {4, 3, 2}, 0, 0);
  expectRamp(seq, {4, 3, 2}, 1, 24);
  EXPECT_EQ(seq.step(0)->spacing(), glm::vec3(0.5f, 0.5f, 1.5f));
  const auto j = describeVolumeFile(path);
  EXPECT_EQ(j["format"], "voreen-dat");
  EXPECT_EQ(j["timesteps"], 2);
  EXPECT_EQ(j["min"], -900);

  EXPECT_NE(errorOf(write("rgb.dat", "ObjectFileName: t0.raw\nResolution: 4 3 2\nFormat: UCHAR\nObjectModel: RGBA\n"))
                .find("ObjectModel"),
            std::string::npos);
  EXPECT_NE(errorOf(write("fmt.dat", "ObjectFileName: t0.raw\nResolution: 4 3 2\nFormat: DOUBLE\n")).find("DOUBLE"),
            std::string::npos);
  EXPECT_NE(errorOf(write("res.dat", "ObjectFileName: t0.raw\nResolution: 4 0 2\nFormat: SHORT\n")).find("Resolution"),
            std::string::npos);
  // A .dat with a FILE.dat.json next to it is raw (the CT head's matrix.dat).
  write("matrix.dat", int16Bytes(ramp(24)));
  write("matrix.dat.json", R"({"format": "voxflow-raw", "file": "matrix.dat", "dimensions": [4, 3, 2], "voxel_type": "int16"})");
  expectRamp(loadVolumeFile(dir_ / "matrix.dat"), {4, 3, 2});
}

TEST_F(FormatFiles, ContentDecidesWhenTheExtensionSaysNothing) {
  write("d.raw", int16Bytes(ramp(24)));
  const auto mhd = write("header.txt", std::string(kMhd) + "ElementDataFile = d.raw\n");
  EXPECT_EQ(describeVolumeFile(mhd, {}, false)["format"], "metaimage");
  write("t0.raw", int16Bytes(ramp(24)));
  const auto dat = write("voreen.header", "ObjectFileName: t0.raw\nResolution: 4 3 2\nFormat: SHORT\n");
  EXPECT_EQ(describeVolumeFile(dat, {}, false)["format"], "voreen-dat");
}

}  // namespace
}  // namespace voxflow

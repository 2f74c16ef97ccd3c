// The NRRD reader: attached and detached headers, raw and gzip, the types
// and their conversions, geometry from space directions against a hand
// computation, 4D channels and time, and headers that must be refused.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "medical_io/tests/unit/test_file_bytes.h"
#include "temp_dir_test.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;
using test::gzipStored;
using test::pack;

class NrrdFiles : public test::TempDirTest {
 protected:
  std::string errorOf(const fs::path& path, const VolumeReadOptions& options = {}) {
    try {
      loadVolumeFile(path, options);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << path << " was read";
    return {};
  }
};

std::vector<std::uint8_t> ramp(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i * 7 % 251);
  return v;
}

TEST_F(NrrdFiles, AttachedRawWithSpaceDirectionsInRasIsPlacedInLps) {
  const auto values = ramp(4 * 3 * 2);
  const auto path = write("ras.nrrd",
                          "NRRD0004\n# a comment\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nspace: "
                          "right-anterior-superior\nspace directions: (0.5,0,0) (0,0.75,0) (0,0,2)\nspace origin: "
                          "(10,20,30)\nkinds: domain domain domain\nencoding: raw\n\n" +
                              pack(values));
  const VolumeSequence seq = loadVolumeFile(path);
  ASSERT_EQ(seq.size(), 1u);
  const Volume& v = *seq.step(0);
  EXPECT_EQ(v.dimensions(), glm::ivec3(4, 3, 2));
  EXPECT_EQ(v.voxelType(), VoxelType::UInt8);
  EXPECT_EQ(v.channels(), 1);
  EXPECT_FLOAT_EQ(v.spacing().x, 0.5f);
  EXPECT_FLOAT_EQ(v.spacing().y, 0.75f);
  EXPECT_FLOAT_EQ(v.spacing().z, 2.0f);
  EXPECT_EQ(v.valueAt(1, 0, 0), values[1]);
  EXPECT_EQ(v.valueAt(3, 2, 1), values[3 + 4 * (2 + 3 * 1)]);
  // By hand: voxel (i, j, k) lies at RAS (10 + 0.5 i, 20 + 0.75 j, 30 + 2 k),
  // which is LPS (-10 - 0.5 i, -20 - 0.75 j, 30 + 2 k); its centre in model
  // space is ((i + 0.5) / 4, (j + 0.5) / 3, (k + 0.5) / 2).
  const glm::mat4 m = v.modelToWorld();
  for (glm::ivec3 ijk : {glm::ivec3(0, 0, 0), glm::ivec3(3, 2, 1), glm::ivec3(1, 2, 0)}) {
    const glm::vec4 model((ijk.x + 0.5f) / 4, (ijk.y + 0.5f) / 3, (ijk.z + 0.5f) / 2, 1);
    const glm::vec4 lps = m * model;
    EXPECT_NEAR(lps.x, -10 - 0.5 * ijk.x, 1e-4);
    EXPECT_NEAR(lps.y, -20 - 0.75 * ijk.y, 1e-4);
    EXPECT_NEAR(lps.z, 30 + 2.0 * ijk.z, 1e-4);
  }
  const auto j = describeVolumeFile(path);
  EXPECT_EQ(j["format"], "nrrd");
  EXPECT_EQ(j["coordinates"], "LPS");
  EXPECT_EQ(j["space"], "right-anterior-superior");
  EXPECT_EQ(j["channels"], 1);
  EXPECT_NEAR(j["model_to_world"][0][3].get<double>(), -10 + 0.25, 1e-9);  // the grid's corner, half a voxel out
}

TEST_F(NrrdFiles, ObliqueLpsDirectionsKeepTheirRotation) {
  // Axis 0 runs along (1, 1, 0) / sqrt2 * 2 mm, axis 1 along (-1, 1, 0) / sqrt2 * 2 mm.
  const double s = std::sqrt(2.0);
  const auto path = write("oblique.nrrd", "NRRD0005\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nspace: LPS\n"
                                          "space directions: (" + std::to_string(s) + "," + std::to_string(s) +
                                              ",0) (-" + std::to_string(s) + "," + std::to_string(s) +
                                              ",0) (0,0,1)\nspace origin: (1,2,3)\nencoding: raw\n\n" +
                                              std::string(8, '\x01'));
  const auto vHeld = loadVolumeFile(path).step(0);
  const Volume& v = *vHeld;
  EXPECT_NEAR(v.spacing().x, 2.0f, 1e-5);
  EXPECT_NEAR(v.spacing().y, 2.0f, 1e-5);
  const glm::vec4 lps = v.modelToWorld() * glm::vec4(0.75f, 0.25f, 0.25f, 1.0f);  // voxel (1, 0, 0)
  EXPECT_NEAR(lps.x, 1 + s, 1e-4);
  EXPECT_NEAR(lps.y, 2 + s, 1e-4);
  EXPECT_NEAR(lps.z, 3, 1e-4);
}

TEST_F(NrrdFiles, DetachedHeaderWithBigEndianInt16AndSkips) {
  const std::vector<std::int16_t> values{-300, -1, 0, 1, 2, 300, 1000, -32768};
  write("data.raw", "skip me\nand me\nXY" + pack(values, true));
  const auto path = write("detached.nhdr", "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nendian: big\n"
                                           "encoding: raw\nspacings: 1.5 2 NaN\nline skip: 2\nbyte skip: 2\n"
                                           "data file: data.raw\n");
  const auto vHeld = loadVolumeFile(path).step(0);
  const Volume& v = *vHeld;
  EXPECT_EQ(v.voxelType(), VoxelType::Int16);
  for (std::size_t i = 0; i < values.size(); ++i)
    EXPECT_EQ(v.valueAt(static_cast<int>(i % 2), static_cast<int>(i / 2 % 2), static_cast<int>(i / 4)), values[i]);
  EXPECT_FLOAT_EQ(v.spacing().x, 1.5f);
  EXPECT_FLOAT_EQ(v.spacing().z, 1.0f);  // NaN: no spacing given
  const auto j = describeVolumeFile(path);
  EXPECT_EQ(j["data_file"], (dir_ / "data.raw").string());
  EXPECT_FALSE(j.contains("coordinates"));  // no space: Volume's default placement
}

TEST_F(NrrdFiles, DetachedGzipDataFile) {
  write("data.raw.gz", gzipStored(pack(std::vector<std::uint16_t>{9, 8, 7, 6, 5, 4, 3, 2})));
  const auto path = write("gz.nhdr", "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 2 2 2\nendian: little\n"
                                     "encoding: gzip\ndata file: data.raw.gz\n");
  const auto held = loadVolumeFile(path).step(0);
  EXPECT_EQ(held->valueAt(0, 0, 0), 9);
  EXPECT_EQ(held->valueAt(1, 1, 1), 2);
  const auto missing = write("missing.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                                             "data file: nowhere.raw\n");
  EXPECT_NE(errorOf(missing).find("nowhere.raw"), std::string::npos);
}

TEST_F(NrrdFiles, ByteSkipMinusOneReadsTheLastBytes) {
  write("tail.raw", "some preamble of any length" + pack(std::vector<std::uint16_t>{1, 2, 3, 4, 5, 6, 7, 8}));
  const auto path = write("tail.nhdr", "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 2 2 2\nendian: little\n"
                                       "encoding: raw\nbyte skip: -1\ndata file: tail.raw\n");
  const auto vHeld = loadVolumeFile(path).step(0);
  const Volume& v = *vHeld;
  EXPECT_EQ(v.voxelType(), VoxelType::UInt16);
  EXPECT_EQ(v.valueAt(0, 0, 0), 1);
  EXPECT_EQ(v.valueAt(1, 1, 1), 8);
}

TEST_F(NrrdFiles, GzipAttachedFloatAndDoubleBecomeFloat32) {
  const std::vector<float> f{0.5f, -1.25f, 3.0f, 1e6f, 0, 0, 0, 7};
  const auto a = write("f.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nendian: little\n"
                                 "encoding: gzip\n\n" + gzipStored(pack(f)));
  const auto vfHeld = loadVolumeFile(a).step(0);
  const Volume& vf = *vfHeld;
  EXPECT_EQ(vf.voxelType(), VoxelType::Float32);
  EXPECT_FLOAT_EQ(static_cast<float>(vf.valueAt(1, 0, 0)), -1.25f);
  EXPECT_TRUE(describeVolumeFile(a)["compressed"].get<bool>());
  const std::vector<double> d{0.5, -1.25, 3.0, 1e6, 0, 0, 0, 7};
  const auto b = write("d.nrrd", "NRRD0004\ntype: double\ndimension: 3\nsizes: 2 2 2\nendian: big\n"
                                 "encoding: gz\n\n" + gzipStored(pack(d, true)));
  const auto vdHeld = loadVolumeFile(b).step(0);
  const Volume& vd = *vdHeld;
  EXPECT_EQ(vd.voxelType(), VoxelType::Float32);
  EXPECT_FLOAT_EQ(static_cast<float>(vd.valueAt(1, 1, 1)), 7.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(vd.valueAt(1, 1, 0)), 1e6f);
  const auto huge = write("huge.nrrd", "NRRD0004\ntype: double\ndimension: 3\nsizes: 1 1 1\nendian: little\n"
                                       "encoding: raw\n\n" + pack(std::vector<double>{1e300}));
  EXPECT_NE(errorOf(huge).find("beyond what float32 holds"), std::string::npos);
}

TEST_F(NrrdFiles, WideIntegersAreNarrowedOnlyWhenEveryValueFits) {
  const auto header = [](const std::string& type) {
    return "NRRD0004\ntype: " + type + "\ndimension: 3\nsizes: 2 2 1\nendian: little\nencoding: raw\n\n";
  };
  const auto u = write("u.nrrd", header("int") + pack(std::vector<std::int32_t>{0, 1, 65535, 7}));
  EXPECT_EQ(loadVolumeFile(u).step(0)->voxelType(), VoxelType::UInt16);
  EXPECT_EQ(loadVolumeFile(u).step(0)->valueAt(0, 1, 0), 65535);
  EXPECT_EQ(describeVolumeFile(u, {}, false)["voxel_type"], "uint16");  // describe reads the values for it
  const auto s = write("s.nrrd", header("int32") + pack(std::vector<std::int32_t>{-5, 1, 32767, 7}));
  EXPECT_EQ(loadVolumeFile(s).step(0)->voxelType(), VoxelType::Int16);
  EXPECT_EQ(loadVolumeFile(s).step(0)->valueAt(0, 0, 0), -5);
  const auto l = write("l.nrrd", header("uint64") + pack(std::vector<std::uint64_t>{3, 1, 2, 0}));
  EXPECT_EQ(loadVolumeFile(l).step(0)->valueAt(0, 0, 0), 3);
  // Beyond 16 bits and not negative: uint32, every value as it is.
  const auto wide = write("wide.nrrd", header("uint32") + pack(std::vector<std::uint32_t>{0, 1, 70000, 4294967295u}));
  EXPECT_EQ(loadVolumeFile(wide).step(0)->voxelType(), VoxelType::UInt32);
  EXPECT_EQ(loadVolumeFile(wide).step(0)->valueAt(0, 1, 0), 70000);
  EXPECT_EQ(loadVolumeFile(wide).step(0)->valueAt(1, 1, 0), 4294967295.0);
  EXPECT_EQ(describeVolumeFile(wide, {}, false)["voxel_type"], "uint32");
  // What no type holds exactly is refused: negatives beyond int16, values beyond 32 bits.
  const auto big = write("big.nrrd", header("int32") + pack(std::vector<std::int32_t>{-1, 1, 70000, 7}));
  const std::string e = errorOf(big);
  EXPECT_NE(e.find("big.nrrd"), std::string::npos) << e;
  EXPECT_NE(e.find("from -1 to 70000"), std::string::npos) << e;
  const auto huge64 = write("huge64.nrrd", header("uint64") + pack(std::vector<std::uint64_t>{0, 1, 1ull << 33, 7}));
  EXPECT_NE(errorOf(huge64).find("beyond int16, uint16 and uint32"), std::string::npos) << errorOf(huge64);
  const auto i8 = write("i8.nrrd", "NRRD0004\ntype: signed char\ndimension: 3\nsizes: 2 1 1\nencoding: raw\n\n" +
                                       pack(std::vector<std::int8_t>{-128, 127}));
  const auto v8Held = loadVolumeFile(i8).step(0);
  const Volume& v8 = *v8Held;
  EXPECT_EQ(v8.voxelType(), VoxelType::Int16);
  EXPECT_EQ(v8.valueAt(0, 0, 0), -128);
}

TEST_F(NrrdFiles, AFirstListAxisIsChannelsInterleaved) {
  // 3 channels of a 2x1x1 grid: voxel 0 is (1, 2, 3), voxel 1 (10, 20, 30).
  const auto path = write("rgb.nrrd", "NRRD0004\ntype: uint8\ndimension: 4\nsizes: 3 2 1 1\nspace: LPS\n"
                                      "space directions: none (1,0,0) (0,1,0) (0,0,1)\nkinds: RGB-color domain "
                                      "domain domain\nencoding: raw\n\n" +
                                          pack(std::vector<std::uint8_t>{1, 2, 3, 10, 20, 30}));
  const auto vHeld = loadVolumeFile(path).step(0);
  const Volume& v = *vHeld;
  EXPECT_EQ(v.channels(), 3);
  EXPECT_EQ(v.dimensions(), glm::ivec3(2, 1, 1));
  EXPECT_EQ(v.valueAt(0, 0, 0, 2), 3);
  EXPECT_EQ(v.valueAt(1, 0, 0, 1), 20);
  EXPECT_EQ(v.channelRange(0), glm::dvec2(1, 10));
  EXPECT_EQ(describeVolumeFile(path)["channels"], 3);
  const auto nine = write("nine.nrrd", "NRRD0004\ntype: uint8\ndimension: 4\nsizes: 9 1 1 1\nkinds: list domain "
                                       "domain domain\nencoding: raw\n\n" + std::string(9, '\0'));
  EXPECT_NE(errorOf(nine).find("at most 8 channels"), std::string::npos);
}

TEST_F(NrrdFiles, ALastTimeAxisIsASequence) {
  std::string data;
  for (int t = 0; t < 3; ++t) data += std::string(8, static_cast<char>(t * 10));
  const auto path = write("cine.nrrd", "NRRD0004\ntype: uint8\ndimension: 4\nsizes: 2 2 2 3\nkinds: domain domain "
                                       "domain time\nspacings: 1 1 1 0.04\naxis mins: nan nan nan 0.5\n"
                                       "encoding: raw\n\n" + data);
  const VolumeSequence seq = loadVolumeFile(path);
  ASSERT_EQ(seq.size(), 3u);
  EXPECT_DOUBLE_EQ(seq.time(0), 0.5);
  EXPECT_DOUBLE_EQ(seq.time(2), 0.58);
  EXPECT_EQ(seq.step(2)->valueAt(1, 1, 1), 20);
  EXPECT_EQ(describeVolumeFile(path)["timesteps"], 3);
  const auto unclear = write("unclear.nrrd", "NRRD0004\ntype: uint8\ndimension: 4\nsizes: 2 2 2 3\nencoding: raw\n\n" + data);
  EXPECT_NE(errorOf(unclear).find("neither 'space directions' nor 'kinds'"), std::string::npos);
}

TEST_F(NrrdFiles, ASlicerSequenceWithFramesFirstIsTimeNotChannels) {
  // 3 frames of a 2x1x1 grid, frame fastest: voxel 0 is 1, 2, 3 over time, voxel 1 is 10, 20, 30.
  const auto path = write("cine.seq.nrrd", "NRRD0004\ntype: uint8\ndimension: 4\nsizes: 3 2 1 1\nspace: LPS\n"
                                           "space directions: none (1,0,0) (0,1,0) (0,0,1)\nkinds: list domain domain "
                                           "domain\nencoding: raw\naxis 0 index type:=numeric\n"
                                           "axis 0 index values:=0 0.5 1.25\n\n" +
                                               pack(std::vector<std::uint8_t>{1, 2, 3, 10, 20, 30}));
  const VolumeSequence seq = loadVolumeFile(path);
  ASSERT_EQ(seq.size(), 3u);
  EXPECT_EQ(seq.step(0)->channels(), 1);
  EXPECT_EQ(seq.step(1)->valueAt(0, 0, 0), 2);
  EXPECT_EQ(seq.step(2)->valueAt(1, 0, 0), 30);
  EXPECT_DOUBLE_EQ(seq.time(2), 1.25);
  const auto j = describeVolumeFile(path, {}, false);
  EXPECT_EQ(j["timesteps"], 3);
  EXPECT_EQ(j["channels"], 1);
}

TEST_F(NrrdFiles, WhatIsNotReadIsRefusedByName) {
  const std::string base = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\n";
  EXPECT_NE(errorOf(write("bz.nrrd", base + "encoding: bzip2\n\n" + std::string(8, 'x'))).find(
                "encoding 'bzip2'; only raw and gzip are read"),
            std::string::npos);
  EXPECT_NE(errorOf(write("txt.nrrd", base + "encoding: text\n\n1 2 3 4 5 6 7 8\n")).find("encoding 'text'"),
            std::string::npos);
  EXPECT_NE(errorOf(write("2d.nrrd", "NRRD0004\ntype: uint8\ndimension: 2\nsizes: 2 2\nencoding: raw\n\n" +
                                         std::string(4, 'x')))
                .find("dimension 2"),
            std::string::npos);
  const auto noEndian = errorOf(write("ne.nrrd", "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n" +
                                                     std::string(16, 'x')));
  EXPECT_NE(noEndian.find("no 'endian' field"), std::string::npos) << noEndian;
  const auto twice = errorOf(write("twice.nrrd", base + "encoding: raw\nencoding: raw\n\n" + std::string(8, 'x')));
  EXPECT_NE(twice.find("twice.nrrd: line 6: the field 'encoding' is given twice"), std::string::npos) << twice;
  const auto list = errorOf(write("list.nhdr", base + "encoding: raw\ndata file: LIST\na.raw\n"));
  EXPECT_NE(list.find("several data files"), std::string::npos) << list;
  const auto outside = errorOf(write("out.nhdr", base + "encoding: raw\ndata file: ../../etc/passwd\n"));
  EXPECT_NE(outside.find("leads outside the header's folder"), std::string::npos) << outside;
  const auto magic = errorOf(write("magic.nrrd", "NRRX0004\n"));
  EXPECT_NE(magic.find("not an NRRD file"), std::string::npos) << magic;
  const auto time = errorOf(write("rast.nrrd", base + "space: RAST\nencoding: raw\n\n" + std::string(8, 'x')));
  EXPECT_NE(time.find("only 3D spaces"), std::string::npos) << time;
}

TEST_F(NrrdFiles, TruncatedAndLyingDataAreErrorsNotVolumes) {
  const std::string header = "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 4 4 4\nendian: little\n";
  const auto cut = errorOf(write("cut.nrrd", header + "encoding: raw\n\n" + std::string(100, 'x')));
  EXPECT_NE(cut.find("cut.nrrd: header says 4x4x4 uint16 (128 bytes of voxels from byte"), std::string::npos) << cut;
  EXPECT_NE(cut.find("holds only 100 bytes"), std::string::npos) << cut;
  const std::string gz = gzipStored(std::string(128, 'x'));
  const auto cutGz = errorOf(write("cut-gz.nrrd", header + "encoding: gzip\n\n" + gz.substr(0, 60)));
  EXPECT_NE(cutGz.find("cut off"), std::string::npos) << cutGz;
  // 2^31-1 cubed: refused from the header, nothing allocated.
  const auto huge = errorOf(write("huge.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2147483647 2147483647 "
                                               "2147483647\nencoding: gzip\n\n" + gz));
  EXPECT_NE(huge.find("more than 2^62 voxels"), std::string::npos) << huge;
  const auto lying = errorOf(write("lying.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1000 1000 1000\n"
                                                 "encoding: gzip\n\n" + gz));
  EXPECT_NE(lying.find("cannot hold that much"), std::string::npos) << lying;
}

}  // namespace
}  // namespace voxflow

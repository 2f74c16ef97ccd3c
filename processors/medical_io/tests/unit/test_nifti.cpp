// The NIfTI-1 reader: 3D and 4D files, .nii and .nii.gz, every supported
// datatype, both byte orders, scaling, and lying or broken headers that must
// become clear errors (never a crash, never output on stderr).
//
// Test files are written here with the official header struct of nifti1.h
// (declarations only, nothing to link), so the reader's own byte offsets are
// checked against an independent definition of the layout.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "medical_io/tests/unit/test_file_bytes.h"
#include "temp_dir_test.h"
#include <nifti/nifti1.h>

#include "medical_io/nifti_reader.h"
#include "voxflow/io/volume_file.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;

static_assert(sizeof(nifti_1_header) == 348, "nifti1.h header layout");

template <typename T>
void putSwapped(T& field) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &field, sizeof(T));
  std::reverse(b, b + sizeof(T));
  std::memcpy(&field, b, sizeof(T));
}

struct NiftiSpec {
  std::array<short, 8> dim{3, 1, 1, 1, 1, 1, 1, 1};
  short datatype = DT_UINT8;
  short bitpix = 8;
  std::array<float, 8> pixdim{1, 1, 1, 1, 1, 1, 1, 1};
  float voxOffset = 352;
  float slope = 0.0f;
  float inter = 0.0f;
  char units = NIFTI_UNITS_MM | NIFTI_UNITS_SEC;
  bool bigEndian = false;
  int sizeofHdr = 348;
  const char* magic = "n+1";
  std::string descrip = "voxflow test";
};

// Header + padding up to vox_offset + voxel bytes (already in file order).
std::string niftiBytes(const NiftiSpec& s, const std::string& voxels) {
  nifti_1_header h;
  std::memset(&h, 0, sizeof h);
  h.sizeof_hdr = s.sizeofHdr;
  for (int i = 0; i < 8; ++i) h.dim[i] = s.dim[i];
  h.datatype = s.datatype;
  h.bitpix = s.bitpix;
  for (int i = 0; i < 8; ++i) h.pixdim[i] = s.pixdim[i];
  h.vox_offset = s.voxOffset;
  h.scl_slope = s.slope;
  h.scl_inter = s.inter;
  h.xyzt_units = s.units;
  std::strncpy(h.descrip, s.descrip.c_str(), sizeof h.descrip - 1);
  std::memcpy(h.magic, s.magic, 4);
  if (s.bigEndian) {
    putSwapped(h.sizeof_hdr);
    for (auto& d : h.dim) putSwapped(d);
    putSwapped(h.datatype);
    putSwapped(h.bitpix);
    for (auto& p : h.pixdim) putSwapped(p);
    putSwapped(h.vox_offset);
    putSwapped(h.scl_slope);
    putSwapped(h.scl_inter);
  }
  std::string out(reinterpret_cast<const char*>(&h), sizeof h);
  out.resize(std::max<std::size_t>(out.size(), static_cast<std::size_t>(s.voxOffset)), '\0');
  return out + voxels;
}

using test::crc32;
using test::gzipStored;
using test::pack;

class NiftiFiles : public voxflow::test::TempDirTest {
 protected:
  // Reads `path` expecting an error; returns its message (and checks that
  // nothing was printed on the way).
  static std::string errorOf(const fs::path& path) {
    ::testing::internal::CaptureStderr();
    ::testing::internal::CaptureStdout();
    std::string message;
    try {
      readNifti(path);
      message = "<no error>";
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    const std::string err = ::testing::internal::GetCapturedStderr();
    const std::string out = ::testing::internal::GetCapturedStdout();
    EXPECT_EQ(err, "") << "the reader printed to stderr";
    EXPECT_EQ(out, "") << "the reader printed to stdout";
    EXPECT_NE(message.find(path.filename().string()), std::string::npos) << "message must name the file: " << message;
    return message;
  }
};

// The first step, kept alive (a reference into a temporary sequence would dangle).
std::shared_ptr<const Volume> firstStep(const fs::path& path) { return readNifti(path).step(0); }

std::vector<std::uint8_t> ramp8(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>((i * 7) % 251);
  return v;
}

TEST_F(NiftiFiles, Reads3DUint8WithSpacing) {
  NiftiSpec s;
  s.dim = {3, 5, 4, 3, 1, 1, 1, 1};
  s.pixdim = {1, 0.5f, 0.75f, 2.0f, 0, 0, 0, 0};
  const auto values = ramp8(60);
  const auto path = write("small.nii", niftiBytes(s, pack(values)));
  const VolumeSequence seq = readNifti(path);
  ASSERT_EQ(seq.size(), 1u);
  EXPECT_EQ(seq.time(0), 0.0);
  const auto v = seq.step(0);
  EXPECT_EQ(v->dimensions(), glm::ivec3(5, 4, 3));
  EXPECT_EQ(v->voxelType(), VoxelType::UInt8);
  EXPECT_EQ(v->spacing(), glm::vec3(0.5f, 0.75f, 2.0f));
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 5; ++x) ASSERT_EQ(v->valueAt(x, y, z), values[(z * 4 + y) * 5 + x]);

  const NiftiHeaderInfo h = readNiftiHeader(path);
  EXPECT_EQ(h.storedType, "uint8");
  EXPECT_FALSE(h.compressed);
  EXPECT_FALSE(h.bigEndian);
  EXPECT_FALSE(h.scaled);
  EXPECT_EQ(h.dataOffset, 352u);
  EXPECT_EQ(h.description, "voxflow test");
}

TEST_F(NiftiFiles, Reads4DInt16GzipWithTimeStamps) {
  NiftiSpec s;
  s.dim = {4, 4, 3, 2, 3, 1, 1, 1};
  s.datatype = DT_INT16;
  s.bitpix = 16;
  s.pixdim = {1, 2.0f, 2.0f, 2.2f, 2000.0f, 0, 0, 0};  // TR 2000 ms
  s.units = NIFTI_UNITS_MM | NIFTI_UNITS_MSEC;
  std::vector<std::int16_t> values;
  for (int t = 0; t < 3; ++t)
    for (int i = 0; i < 24; ++i) values.push_back(static_cast<std::int16_t>(t * 1000 - 500 + i));
  const auto path = write("series.nii.gz", gzipStored(niftiBytes(s, pack(values))));
  const VolumeSequence seq = readNifti(path);
  ASSERT_EQ(seq.size(), 3u);
  EXPECT_DOUBLE_EQ(seq.time(0), 0.0);
  EXPECT_DOUBLE_EQ(seq.time(1), 2.0);
  EXPECT_DOUBLE_EQ(seq.time(2), 4.0);
  for (int t = 0; t < 3; ++t) {
    const auto v = seq.step(t);
    EXPECT_EQ(v->dimensions(), glm::ivec3(4, 3, 2));
    EXPECT_EQ(v->voxelType(), VoxelType::Int16);
    EXPECT_EQ(v->spacing(), glm::vec3(2.0f, 2.0f, 2.2f));
    EXPECT_EQ(v->valueAt(0, 0, 0), t * 1000 - 500);
    EXPECT_EQ(v->valueAt(3, 2, 1), t * 1000 - 500 + 23);
    EXPECT_EQ(v->valueRange(), glm::dvec2(t * 1000 - 500, t * 1000 - 500 + 23));
  }
  EXPECT_TRUE(readNiftiHeader(path).compressed);
  // The same bytes as two gzip members one after the other (cat a.gz b.gz):
  // one stream of data, as gzip itself reads it.
  const std::string bytes = niftiBytes(s, pack(values));
  const auto split = write("members.nii.gz", gzipStored(bytes.substr(0, 300)) + gzipStored(bytes.substr(300)));
  const VolumeSequence again = readNifti(split);
  ASSERT_EQ(again.size(), 3u);
  for (int t = 0; t < 3; ++t)
    EXPECT_TRUE(std::equal(again.step(t)->bytes().begin(), again.step(t)->bytes().end(), seq.step(t)->bytes().begin()));
}

TEST_F(NiftiFiles, ReadsBigEndianFiles) {
  NiftiSpec s;
  s.dim = {3, 3, 2, 1, 1, 1, 1, 1};
  s.datatype = DT_FLOAT32;
  s.bitpix = 32;
  s.pixdim = {1, 0.25f, 0.5f, 4.0f, 0, 0, 0, 0};
  s.bigEndian = true;
  const std::vector<float> values{-1.5f, 0.0f, 3.25f, 1e6f, -7.0f, 0.125f};
  const auto path = write("be.nii", niftiBytes(s, pack(values, true)));
  const auto v = firstStep(path);
  EXPECT_EQ(v->voxelType(), VoxelType::Float32);
  EXPECT_EQ(v->spacing(), glm::vec3(0.25f, 0.5f, 4.0f));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(v->valueAt(i % 3, i / 3, 0), values[i]);
  EXPECT_TRUE(readNiftiHeader(path).bigEndian);

  // uint16 too, through gzip.
  NiftiSpec u = s;
  u.datatype = DT_UINT16;
  u.bitpix = 16;
  const std::vector<std::uint16_t> u16{0, 1, 256, 65535, 4660, 300};
  const auto w = firstStep(write("be16.nii.gz", gzipStored(niftiBytes(u, pack(u16, true)))));
  EXPECT_EQ(w->voxelType(), VoxelType::UInt16);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(w->valueAt(i % 3, i / 3, 0), u16[i]);
}

TEST_F(NiftiFiles, ConvertsOtherDatatypes) {
  NiftiSpec s;
  s.dim = {3, 4, 1, 1, 1, 1, 1, 1};
  {
    s.datatype = DT_INT8;
    s.bitpix = 8;
    const auto v = firstStep(write("i8.nii", niftiBytes(s, pack(std::vector<std::int8_t>{-128, -1, 0, 127}))));
    EXPECT_EQ(v->voxelType(), VoxelType::Int16);
    EXPECT_EQ(v->valueAt(0, 0, 0), -128);
    EXPECT_EQ(v->valueAt(1, 0, 0), -1);
    EXPECT_EQ(v->valueAt(3, 0, 0), 127);
  }
  {
    s.datatype = DT_INT32;
    s.bitpix = 32;
    const auto v = firstStep(write("i32.nii", niftiBytes(s, pack(std::vector<std::int32_t>{-100000, 5, 0, 70000}))));
    EXPECT_EQ(v->voxelType(), VoxelType::Float32);
    EXPECT_EQ(v->valueAt(0, 0, 0), -100000.0);
    EXPECT_EQ(v->valueAt(3, 0, 0), 70000.0);
    EXPECT_EQ(readNiftiHeader(dir_ / "i32.nii").storedType, "int32");
  }
  {
    s.datatype = DT_FLOAT64;
    s.bitpix = 64;
    s.bigEndian = true;
    const auto v = firstStep(write("f64.nii", niftiBytes(s, pack(std::vector<double>{0.5, -2.25, 1e-3, 42.0}, true))));
    EXPECT_EQ(v->voxelType(), VoxelType::Float32);
    EXPECT_EQ(v->valueAt(1, 0, 0), -2.25);
    EXPECT_FLOAT_EQ(static_cast<float>(v->valueAt(2, 0, 0)), 1e-3f);
  }
  {
    s.datatype = DT_UINT32;
    s.bitpix = 32;
    s.bigEndian = false;
    const auto v = firstStep(write("u32.nii", niftiBytes(s, pack(std::vector<std::uint32_t>{4000000000u, 1, 2, 3}))));
    EXPECT_FLOAT_EQ(static_cast<float>(v->valueAt(0, 0, 0)), 4e9f);
  }
}

TEST_F(NiftiFiles, AppliesSlopeAndInterceptOnlyWhenTheyChangeValues) {
  NiftiSpec s;
  s.dim = {3, 3, 1, 1, 1, 1, 1, 1};
  s.datatype = DT_INT16;
  s.bitpix = 16;
  const std::string data = pack(std::vector<std::int16_t>{-4, 0, 10});
  s.slope = 2.0f;
  s.inter = -10.0f;
  const auto scaled = firstStep(write("scaled.nii", niftiBytes(s, data)));
  EXPECT_EQ(scaled->voxelType(), VoxelType::Float32);
  EXPECT_EQ(scaled->valueAt(0, 0, 0), -18.0);
  EXPECT_EQ(scaled->valueAt(1, 0, 0), -10.0);
  EXPECT_EQ(scaled->valueAt(2, 0, 0), 10.0);
  EXPECT_TRUE(readNiftiHeader(dir_ / "scaled.nii").scaled);

  s.slope = 1.0f;
  s.inter = 0.0f;
  const auto identity = firstStep(write("identity.nii", niftiBytes(s, data)));
  EXPECT_EQ(identity->voxelType(), VoxelType::Int16);
  EXPECT_EQ(identity->valueAt(0, 0, 0), -4.0);

  s.slope = 0.0f;  // "no scaling" by the standard, whatever inter says
  s.inter = 100.0f;
  const auto none = firstStep(write("none.nii", niftiBytes(s, data)));
  EXPECT_EQ(none->voxelType(), VoxelType::Int16);
  EXPECT_EQ(none->valueAt(2, 0, 0), 10.0);
}

TEST_F(NiftiFiles, HonoursVoxOffsetAndUnits) {
  NiftiSpec s;
  s.dim = {3, 2, 2, 1, 1, 1, 1, 1};
  s.voxOffset = 416;  // room for an extension we do not read
  s.pixdim = {1, 0.001f, 0.002f, 0.003f, 0, 0, 0, 0};
  s.units = NIFTI_UNITS_METER;
  const auto path = write("offset.nii", niftiBytes(s, pack(std::vector<std::uint8_t>{9, 8, 7, 6})));
  const auto v = firstStep(path);
  EXPECT_EQ(v->valueAt(0, 0, 0), 9.0);
  EXPECT_EQ(v->valueAt(1, 1, 0), 6.0);
  EXPECT_NEAR(v->spacing().x, 1.0f, 1e-5f);
  EXPECT_NEAR(v->spacing().z, 3.0f, 1e-5f);
  EXPECT_EQ(readNiftiHeader(path).dataOffset, 416u);

  // Zero or negative pixdim: spacing 1 and |pixdim| respectively.
  s.voxOffset = 352;
  s.pixdim = {-1, 0.0f, -2.0f, NAN, 0, 0, 0, 0};
  s.units = NIFTI_UNITS_MM;
  const auto w = firstStep(write("pix.nii", niftiBytes(s, pack(std::vector<std::uint8_t>{1, 2, 3, 4}))));
  EXPECT_EQ(w->spacing(), glm::vec3(1.0f, 2.0f, 1.0f));
}

TEST_F(NiftiFiles, TimeStepsInOtherUnits) {
  NiftiSpec s;
  s.dim = {4, 1, 1, 1, 3, 1, 1, 1};
  s.pixdim = {1, 1, 1, 1, 0.5f, 0, 0, 0};
  s.units = NIFTI_UNITS_MM | NIFTI_UNITS_SEC;
  const auto seconds = readNifti(write("s.nii", niftiBytes(s, pack(ramp8(3)))));
  EXPECT_DOUBLE_EQ(seconds.time(2), 1.0);
  s.pixdim[4] = 250000.0f;
  s.units = NIFTI_UNITS_MM | NIFTI_UNITS_USEC;
  EXPECT_DOUBLE_EQ(readNifti(write("us.nii", niftiBytes(s, pack(ramp8(3))))).time(1), 0.25);
  s.pixdim[4] = 1500.0f;  // "1500 s": milliseconds written under the seconds code
  s.units = NIFTI_UNITS_MM | NIFTI_UNITS_SEC;
  EXPECT_DOUBLE_EQ(readNifti(write("fsl.nii", niftiBytes(s, pack(ramp8(3))))).time(1), 1.5);
  EXPECT_TRUE(readNiftiHeader(dir_ / "fsl.nii").timeStepAssumedMilliseconds);
  s.pixdim[4] = 0.0f;  // no TR: steps are numbered
  EXPECT_DOUBLE_EQ(readNifti(write("none.nii", niftiBytes(s, pack(ramp8(3))))).time(2), 2.0);
}

TEST_F(NiftiFiles, TruncatedFileIsAClearError) {
  NiftiSpec s;
  s.dim = {3, 181, 217, 181, 1, 1, 1, 1};  // ch2's header ...
  const auto path = write("ch2.nii", niftiBytes(s, std::string(3200000, '\x11')));  // ... with 3.2 MB
  const std::string m = errorOf(path);
  EXPECT_NE(m.find("181x217x181 uint8"), std::string::npos) << m;
  EXPECT_NE(m.find("7.1 MB"), std::string::npos) << m;
  EXPECT_NE(m.find("holds only 3.2 MB"), std::string::npos) << m;
  EXPECT_THROW(readNiftiHeader(path), std::runtime_error) << "a plain file's size is known from the header";
}

TEST_F(NiftiFiles, LyingGzipHeaderIsAClearError) {
  NiftiSpec s;
  s.dim = {4, 64, 64, 32, 5, 1, 1, 1};
  s.datatype = DT_INT16;
  s.bitpix = 16;
  const auto path = write("lying.nii.gz", gzipStored(niftiBytes(s, std::string(64 * 64 * 32 * 2 + 100, '\0'))));
  const std::string m = errorOf(path);
  EXPECT_NE(m.find("64x64x32x5 int16"), std::string::npos) << m;
  EXPECT_NE(m.find("holds only"), std::string::npos) << m;

  // A header claiming far more than any gzip of this size can hold fails
  // before anything is inflated.
  s.dim = {3, 30000, 30000, 30000, 1, 1, 1, 1};
  const auto huge = write("huge.nii.gz", gzipStored(niftiBytes(s, std::string(1000, '\0'))));
  const std::string h = errorOf(huge);
  EXPECT_NE(h.find("cannot hold"), std::string::npos) << h;
  EXPECT_THROW(readNiftiHeader(huge), std::runtime_error);
}

TEST_F(NiftiFiles, CutOffGzipStreamIsAClearError) {
  NiftiSpec s;
  s.dim = {3, 100, 100, 10, 1, 1, 1, 1};
  const std::string gz = gzipStored(niftiBytes(s, std::string(100000, '\x05')));
  const auto path = write("cut.nii.gz", gz.substr(0, gz.size() / 2));
  const std::string m = errorOf(path);
  EXPECT_NE(m.find("holds only"), std::string::npos) << m;
  EXPECT_NE(m.find("cut off"), std::string::npos) << m;
}

TEST_F(NiftiFiles, CorruptGzipDataIsAClearError) {
  NiftiSpec s;
  s.dim = {3, 10, 10, 10, 1, 1, 1, 1};
  std::string gz = gzipStored(niftiBytes(s, std::string(1000, '\x05')));
  gz[12] = static_cast<char>(gz[12] ^ 0x5a);  // the stored block's NLEN no longer matches LEN
  const std::string m = errorOf(write("corrupt.nii.gz", gz));
  EXPECT_NE(m.find("corrupt"), std::string::npos) << m;
}

TEST_F(NiftiFiles, BrokenHeadersAreClearErrors) {
  const std::string data(64, '\0');
  NiftiSpec s;
  s.dim = {3, 4, 4, 4, 1, 1, 1, 1};

  EXPECT_NE(errorOf(write("short.nii", niftiBytes(s, data).substr(0, 200))).find("348"), std::string::npos);
  EXPECT_NE(errorOf(write("empty.nii", "")).find("348"), std::string::npos);
  EXPECT_NE(errorOf(write("text.nii", std::string(400, 'x'))).find("not a NIfTI-1 file"), std::string::npos);

  NiftiSpec n2 = s;
  n2.sizeofHdr = 540;
  EXPECT_NE(errorOf(write("n2.nii", niftiBytes(n2, data))).find("NIfTI-2"), std::string::npos);

  NiftiSpec pair = s;
  pair.magic = "ni1";
  EXPECT_NE(errorOf(write("pair.nii", niftiBytes(pair, data))).find(".hdr/.img"), std::string::npos);

  NiftiSpec analyze = s;
  analyze.magic = "\0\0\0";
  EXPECT_NE(errorOf(write("analyze.nii", niftiBytes(analyze, data))).find("magic"), std::string::npos);

  NiftiSpec dim0 = s;
  dim0.dim[0] = 0;
  EXPECT_NE(errorOf(write("dim0.nii", niftiBytes(dim0, data))).find("dim[0]"), std::string::npos);

  NiftiSpec negative = s;
  negative.dim[2] = -4;
  EXPECT_NE(errorOf(write("neg.nii", niftiBytes(negative, data))).find("dim[2] = -4"), std::string::npos);

  NiftiSpec fiveD = s;
  fiveD.dim = {5, 4, 4, 1, 1, 3, 1, 1};
  EXPECT_NE(errorOf(write("5d.nii", niftiBytes(fiveD, std::string(48, '\0')))).find("3D and 4D"), std::string::npos);

  NiftiSpec rgb = s;
  rgb.datatype = DT_RGB24;
  rgb.bitpix = 24;
  EXPECT_NE(errorOf(write("rgb.nii", niftiBytes(rgb, std::string(192, '\0')))).find("rgb24"), std::string::npos);

  NiftiSpec unknown = s;
  unknown.datatype = 999;
  EXPECT_NE(errorOf(write("dt.nii", niftiBytes(unknown, data))).find("999"), std::string::npos);

  NiftiSpec beyond = s;
  beyond.voxOffset = 100000;
  EXPECT_NE(errorOf(write("beyond.nii", niftiBytes(beyond, "").substr(0, 348))).find("holds only"), std::string::npos);

  EXPECT_NE(errorOf(dir_ / "missing.nii").find("no such file"), std::string::npos);
}

// Real deflate (not only stored blocks), when the system's gzip is there.
TEST_F(NiftiFiles, ReadsRealGzipAndReportsItsTruncation) {
  if (std::system("gzip --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gzip command";
  NiftiSpec s;
  s.dim = {4, 32, 32, 16, 2, 1, 1, 1};
  s.datatype = DT_INT16;
  s.bitpix = 16;
  std::vector<std::int16_t> values(32 * 32 * 16 * 2);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<std::int16_t>((i * 2654435761u) >> 20);
  const auto plain = write("real.nii", niftiBytes(s, pack(values)));
  ASSERT_EQ(std::system(("gzip -kf '" + plain.string() + "'").c_str()), 0);
  const fs::path gz = dir_ / "real.nii.gz";
  const VolumeSequence seq = readNifti(gz);
  ASSERT_EQ(seq.size(), 2u);
  EXPECT_EQ(seq.step(1)->valueAt(31, 31, 15), values.back());
  EXPECT_EQ(seq.step(0)->valueAt(5, 6, 7), values[(7 * 32 + 6) * 32 + 5]);

  std::ifstream in(gz, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string m = errorOf(write("realcut.nii.gz", bytes.substr(0, bytes.size() * 2 / 3)));
  EXPECT_NE(m.find("holds only"), std::string::npos) << m;
}

TEST_F(NiftiFiles, DescribeVolumeFileReportsTheFields) {
  NiftiSpec s;
  s.dim = {4, 6, 5, 4, 2, 1, 1, 1};
  s.datatype = DT_INT16;
  s.bitpix = 16;
  s.pixdim = {1, 0.9f, 0.9f, 1.5f, 2.5f, 0, 0, 0};
  std::vector<std::int16_t> values(6 * 5 * 4 * 2, 7);
  values[3] = -1024;
  values[200] = 3033;
  const auto path = write("Described.NII.GZ", gzipStored(niftiBytes(s, pack(values))));
  const auto j = describeVolumeFile(path);
  EXPECT_EQ(j["file"], path.string());
  EXPECT_EQ(j["format"], "nifti-1");
  EXPECT_EQ(j["compressed"], true);
  EXPECT_EQ(j["dimensions"], nlohmann::json::parse("[6, 5, 4]"));
  EXPECT_EQ(j["timesteps"], 2);
  EXPECT_EQ(j["spacing"], nlohmann::json::parse("[0.9, 0.9, 1.5]"));
  EXPECT_EQ(j["voxel_type"], "int16");
  EXPECT_EQ(j["stored_type"], "int16");
  EXPECT_EQ(j["min"], -1024);
  EXPECT_EQ(j["max"], 3033);
  EXPECT_TRUE(j["min"].is_number_integer());
  EXPECT_EQ(j["times"], nlohmann::json::parse("[0.0, 2.5]"));
  EXPECT_EQ(loadVolumeFile(path).size(), 2u) << "extensions match case-insensitively";
}

}  // namespace
}  // namespace voxflow

// NIfTI-2 single files and NIfTI-1 .hdr/.img pairs, read by the one NIfTI reader:
// files written here with the official header structs (nifti2.h, nifti1.h)
// load back with their voxels, spacing, time steps, scaling and sform.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nifti/nifti1.h>
#include <nifti/nifti2.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "temp_dir_test.h"
#include "voxflow/io/volume_file.h"

namespace voxflow {
namespace {

template <typename T>
std::string bytesOf(const std::vector<T>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

class Nifti2Files : public voxflow::test::TempDirTest {};

TEST_F(Nifti2Files, ANifti2FileLoadsWithItsGeometryAndSteps) {
  nifti_2_header h;
  std::memset(&h, 0, sizeof h);
  h.sizeof_hdr = 540;
  std::memcpy(h.magic, "n+2\0\r\n\032\n", 8);
  h.datatype = DT_INT16;
  h.bitpix = 16;
  const std::int64_t dims[8] = {4, 3, 2, 2, 2, 1, 1, 1};
  std::memcpy(h.dim, dims, sizeof dims);
  const double pix[8] = {1, 0.5, 0.75, 2, 1.5, 0, 0, 0};
  std::memcpy(h.pixdim, pix, sizeof pix);
  h.vox_offset = 544;
  h.scl_slope = 2;
  h.scl_inter = -1;
  h.xyzt_units = NIFTI_UNITS_MM | NIFTI_UNITS_SEC;
  h.sform_code = NIFTI_XFORM_SCANNER_ANAT;
  const double srow[3][4] = {{0.5, 0, 0, -10}, {0, 0.75, 0, 20}, {0, 0, 2, 5}};
  std::memcpy(h.srow_x, srow[0], sizeof srow[0]);
  std::memcpy(h.srow_y, srow[1], sizeof srow[1]);
  std::memcpy(h.srow_z, srow[2], sizeof srow[2]);
  std::vector<std::int16_t> values(24);
  for (int i = 0; i < 24; ++i) values[i] = static_cast<std::int16_t>(i * 3 - 30);
  const auto path = write("two.nii", std::string(reinterpret_cast<const char*>(&h), sizeof h) + std::string(4, '\0') +
                                         bytesOf(values));
  const VolumeSequence seq = loadVolumeFile(path);
  ASSERT_EQ(seq.size(), 2u);
  EXPECT_DOUBLE_EQ(seq.time(1), 1.5);
  const auto v = seq.step(1);
  EXPECT_EQ(v->dimensions(), glm::ivec3(3, 2, 2));
  EXPECT_EQ(v->voxelType(), VoxelType::Float32);
  EXPECT_EQ(v->spacing(), glm::vec3(0.5f, 0.75f, 2.0f));
  EXPECT_EQ(v->valueAt(2, 1, 1), (values[12 + 11]) * 2.0 - 1.0);
  // sform (RAS) -> LPS: voxel (0,0,0) at (10, -20, 5).
  const glm::vec3 p(v->modelToWorld() * glm::vec4(0.5f / 3, 0.5f / 2, 0.5f / 2, 1.0f));
  EXPECT_NEAR(p.x, 10.0f, 1e-4);
  EXPECT_NEAR(p.y, -20.0f, 1e-4);
  EXPECT_NEAR(p.z, 5.0f, 1e-4);
  const auto j = describeVolumeFile(path);
  EXPECT_EQ(j["format"], "nifti-2");
  EXPECT_EQ(j["orientation"], "sform");
  EXPECT_EQ(j["timesteps"], 2);
}

TEST_F(Nifti2Files, AHdrImgPairLoadsFromEitherName) {
  nifti_1_header h;
  std::memset(&h, 0, sizeof h);
  h.sizeof_hdr = 348;
  std::memcpy(h.magic, "ni1", 4);
  h.dim[0] = 3;
  h.dim[1] = 4;
  h.dim[2] = 2;
  h.dim[3] = 1;
  for (int i = 4; i < 8; ++i) h.dim[i] = 1;
  h.datatype = DT_UINT8;
  h.bitpix = 8;
  h.pixdim[1] = h.pixdim[2] = h.pixdim[3] = 1.25f;
  h.vox_offset = 0;
  write("pair.hdr", std::string(reinterpret_cast<const char*>(&h), sizeof h));
  write("pair.img", std::string("\x01\x02\x03\x04\x05\x06\x07\x08", 8));
  for (const char* name : {"pair.hdr", "pair.img"}) {
    const VolumeSequence seq = loadVolumeFile(dir_ / name);
    const auto v = seq.step(0);
    EXPECT_EQ(v->dimensions(), glm::ivec3(4, 2, 1)) << name;
    EXPECT_EQ(v->voxelType(), VoxelType::UInt8);
    EXPECT_EQ(v->valueAt(3, 1, 0), 8.0);
    EXPECT_FLOAT_EQ(v->spacing().x, 1.25f);
  }
  EXPECT_EQ(describeVolumeFile(dir_ / "pair.hdr")["format"], "nifti-1-pair");
  // A pair whose .img is too short: a clear error naming it.
  write("short.hdr", std::string(reinterpret_cast<const char*>(&h), sizeof h));
  write("short.img", "\x01\x02");
  std::string m;
  try {
    loadVolumeFile(dir_ / "short.hdr");
  } catch (const std::runtime_error& e) {
    m = e.what();
  }
  EXPECT_NE(m.find("short.img holds only 2 bytes"), std::string::npos) << m;
}

}  // namespace
}  // namespace voxflow

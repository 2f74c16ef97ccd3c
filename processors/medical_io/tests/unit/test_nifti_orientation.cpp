// NIfTI orientation: the sform when set (preferred, as the standard says),
// else the qform, converted from NIfTI's RAS to Voxflow's LPS; neither keeps
// Volume's default placement. Files written with nifti1.h's header struct.
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nifti/nifti1.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "temp_dir_test.h"
#include "medical_io/nifti_reader.h"
#include "voxflow/io/volume_file.h"

namespace voxflow {
namespace {

nifti_1_header header() {
  nifti_1_header h;
  std::memset(&h, 0, sizeof h);
  h.sizeof_hdr = 348;
  h.dim[0] = 3;
  h.dim[1] = 4;
  h.dim[2] = 3;
  h.dim[3] = 2;
  for (int i = 4; i < 8; ++i) h.dim[i] = 1;
  h.datatype = DT_UINT8;
  h.bitpix = 8;
  h.pixdim[0] = 1;
  h.pixdim[1] = 2;
  h.pixdim[2] = 3;
  h.pixdim[3] = 4;
  h.vox_offset = 352;
  h.xyzt_units = NIFTI_UNITS_MM;
  std::memcpy(h.magic, "n+1", 4);
  return h;
}

class NiftiOrientation : public voxflow::test::TempDirTest {
 protected:
  std::shared_ptr<const Volume> read(const nifti_1_header& h, const std::string& name) {
    std::string bytes(reinterpret_cast<const char*>(&h), sizeof h);
    bytes += std::string(4, '\0') + std::string(24, '\x07');
    return readNifti(write(name, bytes)).step(0);
  }
  static glm::dvec3 centreOf(const Volume& v, glm::ivec3 index) {
    const glm::dvec3 model = (glm::dvec3(index) + 0.5) / glm::dvec3(v.dimensions());
    return glm::dvec3(glm::dmat4(v.modelToWorld()) * glm::dvec4(model, 1.0));
  }
};

TEST_F(NiftiOrientation, SformIsPreferredAndBecomesLps) {
  nifti_1_header h = header();
  h.sform_code = NIFTI_XFORM_SCANNER_ANAT;
  // RAS: i -> +y (anterior) 2 mm, j -> -x (right to left) 3 mm, k -> +z 4 mm.
  const float srow[3][4] = {{0, -3, 0, 10}, {2, 0, 0, -20}, {0, 0, 4, 30}};
  std::memcpy(h.srow_x, srow[0], sizeof srow[0]);
  std::memcpy(h.srow_y, srow[1], sizeof srow[1]);
  std::memcpy(h.srow_z, srow[2], sizeof srow[2]);
  h.qform_code = NIFTI_XFORM_SCANNER_ANAT;  // a different qform must be ignored
  h.quatern_b = 1;
  const auto v = read(h, "s.nii");
  EXPECT_EQ(readNiftiHeader(dir_ / "s.nii").orientation, "sform");
  for (glm::ivec3 ijk : {glm::ivec3(0, 0, 0), glm::ivec3(3, 2, 1), glm::ivec3(1, 2, 0)}) {
    const glm::dvec3 ras(-3.0 * ijk.y + 10, 2.0 * ijk.x - 20, 4.0 * ijk.z + 30);
    const glm::dvec3 lps(-ras.x, -ras.y, ras.z);
    EXPECT_NEAR(glm::length(centreOf(*v, ijk) - lps), 0.0, 1e-4) << ijk.x << ijk.y << ijk.z;
  }
  const auto j = describeVolumeFile(dir_ / "s.nii", {}, false);
  EXPECT_EQ(j["orientation"], "sform");
  const glm::dmat4 m(v->modelToWorld());
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(j["model_to_world"][r][c].get<double>(), m[c][r], 1e-4) << r << "," << c;
}

TEST_F(NiftiOrientation, QformWhenThereIsNoSform) {
  nifti_1_header h = header();
  h.qform_code = NIFTI_XFORM_SCANNER_ANAT;
  // 180 degrees about z (quaternion b=c=0, d=1): i -> -x, j -> -y in RAS,
  // which is +x, +y in LPS.
  h.quatern_d = 1;
  h.qoffset_x = 5;
  h.qoffset_y = 6;
  h.qoffset_z = 7;
  const auto v = read(h, "q.nii");
  EXPECT_EQ(readNiftiHeader(dir_ / "q.nii").orientation, "qform");
  const glm::dvec3 p = centreOf(*v, {1, 2, 1});
  EXPECT_NEAR(p.x, -5 + 2.0 * 1, 1e-4);
  EXPECT_NEAR(p.y, -6 + 3.0 * 2, 1e-4);
  EXPECT_NEAR(p.z, 7 + 4.0 * 1, 1e-4);
}

TEST_F(NiftiOrientation, NeitherKeepsTheDefaultPlacement) {
  const auto v = read(header(), "none.nii");
  EXPECT_EQ(readNiftiHeader(dir_ / "none.nii").orientation, "none");
  const glm::dvec3 c(glm::dmat4(v->modelToWorld()) * glm::dvec4(0.5, 0.5, 0.5, 1.0));
  EXPECT_NEAR(glm::length(c), 0.0, 1e-6) << "centred at the origin";
}

// ch2.nii.gz (../shared/DATA.md) is in MNI space. Its header's sform is
// srow_x = (1 0 0 -90), srow_y = (0 1 0 -125), srow_z = (0 0 1 -71) (RAS):
// i runs toward the patient's right (-x in LPS), j anterior (-y), k superior,
// and voxel (0,0,0) lies at RAS (-90, -125, -71) = LPS (90, 125, -71).
TEST(NiftiOrientationRealData, Ch2IsPlacedInMniSpace) {
  const char* env = std::getenv("VOXFLOW_DATA_DIR");
  const std::filesystem::path file =
      (env && *env ? std::filesystem::path(env) : std::filesystem::path(VOXFLOW_SOURCE_DIR) / "data-cache") / "mri/ch2.nii.gz";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "real data missing: " << file << " -- run scripts/fetch-data.sh";
  const NiftiHeaderInfo h = readNiftiHeader(file);
  EXPECT_EQ(h.orientation, "sform");
  const auto v = readNifti(file).step(0);
  EXPECT_EQ(v->dimensions(), glm::ivec3(181, 217, 181));
  const glm::dvec3 centre(glm::dmat4(v->modelToWorld()) * glm::dvec4(0.5, 0.5, 0.5, 1.0));
  EXPECT_LT(glm::length(centre), 40.0) << "MNI space is centred near the anterior commissure";
  const glm::dmat4 m(v->modelToWorld());
  EXPECT_NEAR(glm::length(glm::dvec3(m[0]) - glm::dvec3(-181, 0, 0)), 0.0, 1e-3);
  EXPECT_NEAR(glm::length(glm::dvec3(m[1]) - glm::dvec3(0, -217, 0)), 0.0, 1e-3);
  EXPECT_NEAR(glm::length(glm::dvec3(m[2]) - glm::dvec3(0, 0, 181)), 0.0, 1e-3);
  const glm::dvec3 first(m * glm::dvec4(0.5 / 181, 0.5 / 217, 0.5 / 181, 1.0));
  EXPECT_NEAR(glm::length(first - glm::dvec3(90, 125, -71)), 0.0, 1e-3);
}

}  // namespace
}  // namespace voxflow

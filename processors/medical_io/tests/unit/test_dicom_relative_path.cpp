// A DICOM file named without a folder, read from its own folder (`voxflow
// info x.dcm`): found by the name it was given, with another series' file
// beside it left out, as with a path that names the folder.
#include <gtest/gtest.h>

#include <filesystem>

#include "medical_io/tests/unit/dicom_slice_writer.h"
#include "medical_io/tests/unit/read_with_module.h"
#include "temp_dir_test.h"

namespace voxflow::test {
namespace {

class DicomRelativePath : public TempDirTest {
 protected:
  void TearDown() override {
    std::filesystem::current_path(before_);
    TempDirTest::TearDown();
  }
  std::filesystem::path before_ = std::filesystem::current_path();
};

TEST_F(DicomRelativePath, AFileNamedWithoutItsFolderIsReadFromTheCurrentFolder) {
  TestImage a;
  a.words = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  TestImage other = a;
  other.seriesUid = "1.2.826.0.1.3680043.2.1143.98.4";  // another series beside it
  other.words.assign(12, 500);
  ASSERT_TRUE(writeImage(a, dir_ / "a.dcm"));
  ASSERT_TRUE(writeImage(other, dir_ / "b.dcm"));
  const VolumeSequence absolute = loadVolumeFile(dir_ / "a.dcm");
  std::filesystem::current_path(dir_);
  const VolumeSequence relative = loadVolumeFile("a.dcm");
  ASSERT_EQ(relative.size(), 1u);
  EXPECT_EQ(relative.step(0)->dimensions(), glm::ivec3(4, 3, 1));
  EXPECT_EQ(relative.step(0)->valueRange(), glm::dvec2(1.0, 12.0));  // a's voxels, not b's
  EXPECT_EQ(std::vector<std::byte>(relative.step(0)->bytes().begin(), relative.step(0)->bytes().end()),
            std::vector<std::byte>(absolute.step(0)->bytes().begin(), absolute.step(0)->bytes().end()));
  EXPECT_EQ(describeVolumeFile("a.dcm").value("format", ""), "dicom");
}

}  // namespace
}  // namespace voxflow::test

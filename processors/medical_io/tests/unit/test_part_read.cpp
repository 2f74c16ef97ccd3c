// Reading only a part of a volume (voxflow/io/part_read.h), as a sort-last
// rank does: for each reader that reads parts, the part holds exactly the
// voxels the whole holds in that box, lies where the box lies in the whole
// (the file's placement and centred), and carries the range the ranks agree
// on; the readers that cannot read a part read the whole and say so.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "medical_io/tests/unit/read_with_module.h"
#include "medical_io/tests/unit/test_file_bytes.h"
#include "temp_dir_test.h"
#include "voxflow/io/part_read.h"
#include "voxflow/sortlast/brick_volume.h"
#include "voxflow/sortlast/kd_partition.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;
using test::gzipStored;
using test::pack;

const glm::ivec3 kDims(9, 7, 5);

std::vector<std::int16_t> values(int steps) {
  std::vector<std::int16_t> v(static_cast<std::size_t>(kDims.x * kDims.y * kDims.z * steps));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::int16_t>(static_cast<int>(i * 37 % 1009) - 300);
  return v;
}

class PartReads : public test::TempDirTest {
 protected:
  // A part read of `box`, whose agreed range is `whole` (as MPI would
  // answer); `asked` records the part's own range.
  std::shared_ptr<PartRead> partOf(VoxelBox box, glm::dvec2 whole = {-1000, 2000}) {
    return std::make_shared<PartRead>(
        [this, box](glm::ivec3 dims) {
          seenDims_ = dims;
          return box;
        },
        [this, whole](glm::dvec2 part) {
          asked_ = part;
          return whole;
        });
  }

  // The part equals the whole's box, voxel for voxel, and lies where it.
  void expectPartOfWhole(const fs::path& path, VoxelBox box, bool centred) {
    VolumeReadOptions wholeOptions;
    wholeOptions.centred = centred;
    const VolumeSequence whole = loadVolumeFile(path, wholeOptions);
    VolumeReadOptions options = wholeOptions;
    options.part = partOf(box);
    const VolumeSequence part = loadVolumeFile(path, options);
    ASSERT_TRUE(options.part->read()) << path << " was read whole";
    EXPECT_EQ(seenDims_, kDims);
    EXPECT_EQ(options.part->read()->wholeDims, kDims);
    EXPECT_EQ(options.part->read()->box, box);
    ASSERT_EQ(part.size(), whole.size());
    for (std::size_t t = 0; t < whole.size(); ++t) {
      const Volume& w = *whole.step(t);
      const Volume& p = *part.step(t);
      const auto cut = sortlast::cropBox(w, box);
      ASSERT_EQ(p.dimensions(), box.size());
      ASSERT_EQ(p.voxelType(), w.voxelType());
      EXPECT_TRUE(std::equal(p.bytes().begin(), p.bytes().end(), cut->bytes().begin(), cut->bytes().end()))
          << "step " << t;
      EXPECT_EQ(options.part->read()->wholeModelToWorld, w.modelToWorld());
      const glm::mat4 a = p.modelToWorld(), b = cut->modelToWorld();
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-4) << "step " << t;
      EXPECT_EQ(p.dataRange(), glm::dvec2(-1000, 2000));
    }
    // The part's own range went to the ranks' agreement, not the whole's.
    glm::dvec2 own = part.step(0)->valueRange();
    for (std::size_t t = 1; t < part.size(); ++t)
      own = {std::min(own.x, part.step(t)->valueRange().x), std::max(own.y, part.step(t)->valueRange().y)};
    EXPECT_EQ(asked_, own);
  }

  glm::ivec3 seenDims_{0};
  glm::dvec2 asked_{0};
};

const char* kNrrdHead =
    "NRRD0004\ntype: short\ndimension: 3\nsizes: 9 7 5\nendian: little\nspace: left-posterior-superior\n"
    "space directions: (0.5,0,0) (0,0.75,0) (0,0,2)\nspace origin: (10,20,30)\n";

TEST_F(PartReads, NrrdRawReadsOnlyTheBoxAndPlacesIt) {
  const auto path = write("ct.nrrd", std::string(kNrrdHead) + "encoding: raw\n\n" + pack(values(1)));
  for (bool centred : {false, true}) {
    expectPartOfWhole(path, {{0, 0, 0}, {5, 7, 5}}, centred);
    expectPartOfWhole(path, {{3, 2, 1}, {9, 6, 4}}, centred);
    expectPartOfWhole(path, {{0, 0, 0}, kDims}, centred);
  }
}

TEST_F(PartReads, NrrdGzipAndTimeStepsAndBigEndian) {
  const std::string head = "NRRD0004\ntype: short\ndimension: 4\nsizes: 9 7 5 3\nkinds: domain domain domain time\n"
                           "endian: big\n";
  const auto path = write("cine.nrrd", head + "encoding: gzip\n\n" + gzipStored(pack(values(3), true)));
  expectPartOfWhole(path, {{4, 0, 2}, {9, 7, 5}}, true);
  const auto raw = write("cine-raw.nrrd", head + "encoding: raw\n\n" + pack(values(3), true));
  expectPartOfWhole(raw, {{1, 1, 1}, {8, 6, 4}}, false);
}

TEST_F(PartReads, RawWithADescriptionAndMetaImage) {
  write("ct.raw", pack(values(1)));
  const auto json = write("ct.json", R"({"format": "voxflow-raw", "file": "ct.raw", "dimensions": [9, 7, 5], "voxel_type": "int16",
                                        "spacing": [0.5, 0.75, 2]})");
  expectPartOfWhole(json, {{2, 0, 0}, {7, 7, 3}}, true);
  const auto mhd = write("ct.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 9 7 5\nElementSpacing = 0.5 0.75 2\n"
                                   "Offset = 10 -20 30\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\n"
                                   "ElementType = MET_SHORT\nElementByteOrderMSB = False\nElementDataFile = ct.raw\n");
  expectPartOfWhole(mhd, {{0, 3, 0}, {9, 7, 5}}, false);
}

TEST_F(PartReads, WhatCannotBeReadInPartsIsReadWhole) {
  // int32 becomes int16 only if every value fits: a part cannot know.
  const std::vector<std::int16_t> narrow = values(1);
  const std::vector<std::int32_t> wide(narrow.begin(), narrow.end());
  const auto int32 =
      write("wide.nrrd", "NRRD0004\ntype: int\ndimension: 3\nsizes: 9 7 5\nendian: little\nencoding: raw\n\n" + pack(wide));
  // Two channels interleaved: each has a range of its own.
  std::vector<std::uint8_t> two(static_cast<std::size_t>(2 * kDims.x * kDims.y * kDims.z), 7);
  const auto channels = write("two.nrrd", "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 2 9 7 5\n"
                                          "kinds: vector domain domain domain\nencoding: raw\n\n" +
                                              pack(two));
  for (const fs::path& path : {int32, channels}) {
    VolumeReadOptions options;
    options.part = partOf({{0, 0, 0}, {4, 7, 5}});
    const VolumeSequence seq = loadVolumeFile(path, options);
    EXPECT_FALSE(options.part->read()) << path;
    EXPECT_EQ(seq.step(0)->dimensions(), kDims) << path;
  }
}

TEST_F(PartReads, ABoxOutsideTheGridIsAProgrammingError) {
  const auto path = write("ct.nrrd", std::string(kNrrdHead) + "encoding: raw\n\n" + pack(values(1)));
  VolumeReadOptions options;
  options.part = partOf({{0, 0, 0}, {10, 7, 5}});
  EXPECT_THROW(loadVolumeFile(path, options), std::logic_error);
}

TEST_F(PartReads, ATruncatedFileIsRefusedAsBefore) {
  const std::string data = pack(values(1));
  const auto path = write("cut.nrrd", std::string(kNrrdHead) + "encoding: gzip\n\n" +
                                          gzipStored(data.substr(0, data.size() / 2)));
  VolumeReadOptions options;
  options.part = partOf({{0, 0, 3}, {9, 7, 5}});
  try {
    loadVolumeFile(path, options);
    ADD_FAILURE() << "a cut file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.nrrd"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace voxflow

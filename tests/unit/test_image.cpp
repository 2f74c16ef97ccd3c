// Image and PNG files: pixel layout, 8-bit conversion, the PNG round trip,
// and that a failed writePng never damages the file that was there.
#include <csignal>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "voxflow/data/image.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;

class ImageFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("voxflow-test-image-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  // An image whose pixels all differ, so that nothing compresses it away.
  static Image pattern(int w, int h) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        img.color(x, y) = glm::vec4((x * 37 + y * 11) % 256, (x * 3 + y * 101) % 256, (x ^ y) % 256,
                                    255 - (x + y) % 200) / 255.0f;
    return img;
  }
  fs::path dir_;
};

TEST(Image, ConstructionClearsColourAndDepth) {
  const Image img(3, 2, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f), 0.75f);
  EXPECT_EQ(img.width(), 3);
  EXPECT_EQ(img.height(), 2);
  EXPECT_EQ(img.size(), glm::ivec2(3, 2));
  EXPECT_FALSE(img.empty());
  EXPECT_EQ(img.colors().size(), 6u);
  EXPECT_EQ(img.depths().size(), 6u);
  EXPECT_EQ(img.color(2, 1), glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_EQ(img.depth(2, 1), 0.75f);
  EXPECT_TRUE(Image().empty());
  EXPECT_TRUE(Image(0, 5).empty());
  EXPECT_THROW(Image(-1, 2), std::invalid_argument);
}

TEST(Image, Rgba8RoundsClampsAndIsRowMajorFromTheTop) {
  Image img(2, 2);
  img.color(1, 0) = glm::vec4(1.0f, 0.5f, 0.0f, 1.0f);
  img.color(0, 1) = glm::vec4(2.0f, -1.0f, std::nanf(""), 0.2f);
  const auto px = img.rgba8();
  ASSERT_EQ(px.size(), 16u);
  // pixel (1,0) is the second of the first row
  EXPECT_EQ(px[4], 255);
  EXPECT_EQ(px[5], 128);  // 0.5 * 255 = 127.5 rounds up
  EXPECT_EQ(px[6], 0);
  EXPECT_EQ(px[7], 255);
  // pixel (0,1) starts the second row: clamped, NaN becomes 0
  EXPECT_EQ(px[8], 255);
  EXPECT_EQ(px[9], 0);
  EXPECT_EQ(px[10], 0);
  EXPECT_EQ(px[11], 51);
}

TEST(Image, WorldDepth) {
  Image img(1, 1);
  img.setDepthRange({10.0f, 30.0f});
  EXPECT_EQ(img.depthRange(), glm::vec2(10.0f, 30.0f));
  EXPECT_FLOAT_EQ(img.worldDepth(0.25f), 15.0f);
}

TEST_F(ImageFiles, PngRoundTripIsExactAt8Bits) {
  const Image img = pattern(37, 23);
  const fs::path file = dir_ / "pattern.png";
  writePng(img, file);
  const std::string bytes = slurp(file);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const Image back = readPng(file);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(back.rgba8(), img.rgba8());
  for (float d : back.depths()) EXPECT_EQ(d, 1.0f);
  // No temporary file is left next to it.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST_F(ImageFiles, PngKeepsTopLeftOrigin) {
  Image img(4, 3, glm::vec4(0, 0, 0, 1));
  img.color(0, 0) = glm::vec4(1, 0, 0, 1);
  img.color(3, 2) = glm::vec4(0, 0, 1, 1);
  writePng(img, dir_ / "corners.png");
  const Image back = readPng(dir_ / "corners.png");
  EXPECT_EQ(back.color(0, 0), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(back.color(3, 2), glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(back.color(3, 0), glm::vec4(0, 0, 0, 1));
}

TEST_F(ImageFiles, WritingOverAnExistingPngReplacesIt) {
  const fs::path file = dir_ / "out.png";
  writePng(pattern(8, 8), file);
  writePng(Image(5, 6, glm::vec4(0, 1, 0, 1)), file);
  EXPECT_EQ(readPng(file).size(), glm::ivec2(5, 6));
}

TEST_F(ImageFiles, FailingWriteIntoMissingFolderNamesThePath) {
  const fs::path file = dir_ / "no" / "such" / "folder" / "out.png";
  try {
    writePng(pattern(4, 4), file);
    FAIL() << "writePng into a missing folder succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
}

TEST_F(ImageFiles, EmptyImageIsAnErrorAndLeavesTheFile) {
  const fs::path file = dir_ / "keep.png";
  writePng(pattern(6, 6), file);
  const std::string before = slurp(file);
  EXPECT_THROW(writePng(Image(), file), std::runtime_error);
  EXPECT_EQ(slurp(file), before);
}

// A write that fails half-way (the disk fills up) must leave the old file
// as it was. RLIMIT_FSIZE makes the write fail for real, even as root.
TEST_F(ImageFiles, WriteFailingMidwayLeavesExistingFileUntouched) {
  const fs::path file = dir_ / "keep.png";
  writePng(pattern(8, 8), file);
  const std::string before = slurp(file);

  auto* oldHandler = std::signal(SIGXFSZ, SIG_IGN);  // get EFBIG instead of a signal
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 200;  // bytes; the PNG below is far larger
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  std::string message;
  try {
    writePng(pattern(300, 300), file);
  } catch (const std::runtime_error& e) {
    threw = true;
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, oldHandler);

  EXPECT_TRUE(threw);
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  EXPECT_EQ(slurp(file), before) << "the old PNG was damaged";
  EXPECT_EQ(readPng(file).size(), glm::ivec2(8, 8));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1) << "a temporary file was left behind";
}

TEST_F(ImageFiles, WriteIntoReadOnlyFolderLeavesExistingFileUntouched) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permissions do not stop root";
  const fs::path file = dir_ / "keep.png";
  writePng(pattern(8, 8), file);
  const std::string before = slurp(file);
  fs::permissions(dir_, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                  fs::perm_options::remove);
  EXPECT_THROW(writePng(pattern(16, 16), file), std::runtime_error);
  fs::permissions(dir_, fs::perms::owner_write, fs::perm_options::add);
  EXPECT_EQ(slurp(file), before);
}

TEST_F(ImageFiles, ReadingBadFilesThrowsNamingThem) {
  const fs::path missing = dir_ / "missing.png";
  try {
    readPng(missing);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
  }
  const fs::path text = dir_ / "text.png";
  std::ofstream(text) << "this is not a png";
  EXPECT_THROW(readPng(text), std::runtime_error);
  // A PNG cut in half.
  const fs::path cut = dir_ / "cut.png";
  writePng(pattern(64, 64), dir_ / "whole.png");
  const std::string whole = slurp(dir_ / "whole.png");
  std::ofstream(cut, std::ios::binary) << whole.substr(0, whole.size() / 2);
  EXPECT_THROW(readPng(cut), std::runtime_error);
}

}  // namespace
}  // namespace voxflow

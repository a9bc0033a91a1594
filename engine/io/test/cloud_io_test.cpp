#include <fstream>

#include <gtest/gtest.h>

#include "engine/io/cloud_io.hpp"
#include "engine/io/test/test_data.hpp"

using namespace pdk;
using namespace pdk::io;
using namespace pdk::io::test;

namespace {

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

void truncate(const std::filesystem::path& path, double keep) {
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, static_cast<std::uintmax_t>(size * keep));
}

}  // namespace

struct EncodingCase {
  std::string file;
  CloudWriteOptions options;
};

class CloudEncodings : public ::testing::TestWithParam<EncodingCase> {};

TEST_P(CloudEncodings, OrganizedCloudWithHolesNormalsAndIntensityReadsBackBitForBit) {
  TempDir dir("enc");
  const auto cloud = organizedCloud(16, 12);
  const auto path = dir / GetParam().file;
  ASSERT_TRUE(writeCloud(path, cloud, GetParam().options));
  auto back = readCloud(path);
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_TRUE(back->isOrganized());
  expectSameCloud(cloud, *back);
}

TEST_P(CloudEncodings, UnorganizedCloudWithoutNormalsReadsBackBitForBit) {
  TempDir dir("enc_plain");
  auto cloud = organizedCloud(40, 1, false, false);
  cloud.points.erase(std::remove_if(cloud.points.begin(), cloud.points.end(),
                                    [](const Eigen::Vector3f& p) { return !p.allFinite(); }),
                     cloud.points.end());
  cloud.width = cloud.points.size();
  const auto path = dir / GetParam().file;
  ASSERT_TRUE(writeCloud(path, cloud, GetParam().options));
  auto back = readCloud(path);
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_FALSE(back->isOrganized());
  EXPECT_FALSE(back->hasNormals());
  EXPECT_FALSE(back->hasIntensity());
  expectSameCloud(cloud, *back);
}

INSTANTIATE_TEST_SUITE_P(
    AllFormats, CloudEncodings,
    ::testing::Values(
        EncodingCase{"c.pcd", {LengthUnit::Metres, PcdEncoding::Ascii, PlyEncoding::Binary}},
        EncodingCase{"c.pcd", {LengthUnit::Metres, PcdEncoding::Binary, PlyEncoding::Binary}},
        EncodingCase{"c.pcd",
                     {LengthUnit::Metres, PcdEncoding::BinaryCompressed, PlyEncoding::Binary}},
        EncodingCase{"c.ply", {LengthUnit::Metres, PcdEncoding::Binary, PlyEncoding::Ascii}},
        EncodingCase{"c.ply", {LengthUnit::Metres, PcdEncoding::Binary, PlyEncoding::Binary}}),
    [](const auto& info) {
      const auto& o = info.param.options;
      if (info.param.file.ends_with(".ply"))
        return std::string(o.ply == PlyEncoding::Ascii ? "PlyAscii" : "PlyBinary");
      return std::string(o.pcd == PcdEncoding::Ascii    ? "PcdAscii"
                         : o.pcd == PcdEncoding::Binary ? "PcdBinary"
                                                        : "PcdBinaryCompressed");
    });

TEST(CloudIo, AllEncodingsOfOneCloudReadTheSame) {
  TempDir dir("same");
  const auto cloud = organizedCloud(9, 7);
  std::vector<PointCloud> read;
  int n = 0;
  for (auto pcd : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    const auto path = dir / ("c" + std::to_string(n++) + ".pcd");
    ASSERT_TRUE(writeCloud(path, cloud, {LengthUnit::Metres, pcd, PlyEncoding::Binary}));
    read.push_back(*readCloud(path));
  }
  for (auto ply : {PlyEncoding::Ascii, PlyEncoding::Binary}) {
    const auto path = dir / ("c" + std::to_string(n++) + ".ply");
    ASSERT_TRUE(writeCloud(path, cloud, {LengthUnit::Metres, PcdEncoding::Binary, ply}));
    read.push_back(*readCloud(path));
  }
  for (const auto& r : read) expectSameCloud(read.front(), r);
}

TEST(CloudIo, StoredNormalsAreRenormalisedAndZeroNormalsDropped) {
  TempDir dir("normals");
  // Hand-written file: one normal of length 3, one zero normal, one unit normal.
  writeText(dir / "n.pcd",
            "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4\n"
            "TYPE F F F F F F\nCOUNT 1 1 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
            "POINTS 3\nDATA ascii\n"
            "0 0 1 0 3 0\n0.1 0 1 0 0 0\n0.2 0 1 0.6 0 0.8\n");
  auto c = readCloud(dir / "n.pcd");
  ASSERT_TRUE(c) << c.error().describe();
  ASSERT_TRUE(c->hasNormals());
  EXPECT_NEAR(c->normals[0].norm(), 1.0f, 1e-6f);
  EXPECT_NEAR(c->normals[0].y(), 1.0f, 1e-6f);
  EXPECT_FALSE(c->normals[1].allFinite());
  EXPECT_NEAR(c->normals[2].x(), 0.6f, 1e-6f);
  EXPECT_NEAR(c->normals[2].norm(), 1.0f, 1e-6f);

  writeText(dir / "z.pcd",
            "VERSION 0.7\nFIELDS x y z normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4\n"
            "TYPE F F F F F F\nCOUNT 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
            "0 0 1 0 0 0\n0.1 0 1 0 0 0\n");
  auto z = readCloud(dir / "z.pcd");
  ASSERT_TRUE(z) << z.error().describe();
  EXPECT_FALSE(z->hasNormals()) << "a file of zero normals has no normals";
}

TEST(CloudIo, WrittenNormalsOfAnyLengthComeBackUnit) {
  TempDir dir("normals3");
  auto cloud = organizedCloud(8, 6);
  for (auto& n : cloud.normals) n *= 3.0f;
  ASSERT_TRUE(writeCloud(dir / "c.ply", cloud));
  auto back = readCloud(dir / "c.ply");
  ASSERT_TRUE(back);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.normals[i].allFinite()) continue;
    EXPECT_NEAR(back->normals[i].norm(), 1.0f, 1e-6f);
    EXPECT_LT((back->normals[i] - cloud.normals[i] / 3.0f).norm(), 1e-6f);
  }
}

TEST(CloudIo, MillimetreFilesAreScaledToMetres) {
  TempDir dir("mm");
  writeText(dir / "mm.ply",
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n1000 -250 800\n12.5 0 1\n");
  auto m = readCloud(dir / "mm.ply", {LengthUnit::Millimetres});
  ASSERT_TRUE(m) << m.error().describe();
  ASSERT_EQ(m->size(), 2u);
  EXPECT_FLOAT_EQ(m->points[0].x(), 1.0f);
  EXPECT_FLOAT_EQ(m->points[0].y(), -0.25f);
  EXPECT_FLOAT_EQ(m->points[0].z(), 0.8f);
  EXPECT_FLOAT_EQ(m->points[1].x(), 0.0125f);
  auto asMetres = readCloud(dir / "mm.ply");
  EXPECT_FLOAT_EQ(asMetres->points[0].x(), 1000.0f);

  // Written in mm and read in mm gives the metres back.
  const auto cloud = organizedCloud(6, 4);
  ASSERT_TRUE(writeCloud(dir / "w.pcd", cloud, {LengthUnit::Millimetres}));
  auto raw = readCloud(dir / "w.pcd");
  auto back = readCloud(dir / "w.pcd", {LengthUnit::Millimetres});
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    EXPECT_NEAR(raw->points[i].z(), cloud.points[i].z() * 1000.0f, 1e-3f);
    EXPECT_NEAR(back->points[i].z(), cloud.points[i].z(), 1e-6f);
  }
  EXPECT_EQ(lengthUnitFromString("mm"), LengthUnit::Millimetres);
  EXPECT_FALSE(lengthUnitFromString("inch"));
}

TEST(CloudIo, OtherFieldTypesAndNamesAreRead) {
  TempDir dir("types");
  // Doubles, PLY-style normal names, 8-bit intensity scaled to [0, 1].
  writeText(dir / "t.pcd",
            "VERSION 0.7\nFIELDS x y z nx ny nz intensity\nSIZE 8 8 8 4 4 4 1\n"
            "TYPE F F F F F F U\nCOUNT 1 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
            "0.5 0.25 1.5 0 0 1 255\n0 0 2 1 0 0 51\n");
  auto c = readCloud(dir / "t.pcd");
  ASSERT_TRUE(c) << c.error().describe();
  EXPECT_FLOAT_EQ(c->points[0].x(), 0.5f);
  EXPECT_FLOAT_EQ(c->points[1].z(), 2.0f);
  ASSERT_TRUE(c->hasNormals());
  EXPECT_FLOAT_EQ(c->normals[1].x(), 1.0f);
  ASSERT_TRUE(c->hasIntensity());
  EXPECT_FLOAT_EQ(c->intensity[0], 1.0f);
  EXPECT_FLOAT_EQ(c->intensity[1], 0.2f);
}

TEST(CloudIo, TruncatedFilesGiveAFormatError) {
  TempDir dir("trunc");
  const auto cloud = organizedCloud(64, 48);
  int n = 0;
  for (auto pcd : {PcdEncoding::Binary, PcdEncoding::BinaryCompressed, PcdEncoding::Ascii}) {
    const auto path = dir / ("t" + std::to_string(n++) + ".pcd");
    ASSERT_TRUE(writeCloud(path, cloud, {LengthUnit::Metres, pcd, PlyEncoding::Binary}));
    truncate(path, 0.5);
    auto r = readCloud(path);
    ASSERT_FALSE(r) << "a truncated PCD (encoding " << n << ") must not read";
    EXPECT_EQ(r.error().code, ErrorCode::FormatError);
    EXPECT_NE(r.error().message.find(path.string()), std::string::npos) << r.error().message;
  }
  const auto ply = dir / "t.ply";
  ASSERT_TRUE(writeCloud(ply, cloud));
  truncate(ply, 0.5);
  auto r = readCloud(ply);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::FormatError);
}

TEST(CloudIo, MissingOrWrongFilesGiveClearErrors) {
  TempDir dir("missing");
  auto missing = readCloud(dir / "nope.pcd");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
  EXPECT_NE(missing.error().message.find("nope.pcd"), std::string::npos);

  writeText(dir / "junk.pcd", "this is not a point cloud\n");
  auto junk = readCloud(dir / "junk.pcd");
  ASSERT_FALSE(junk);
  EXPECT_EQ(junk.error().code, ErrorCode::FormatError);

  for (const char* text :
       {"garbage\n", "ply\nformat ascii 1.0\nelement vertex 5\n",
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nend_header\n1\n"}) {
    writeText(dir / "junk.ply", text);
    auto ply = readCloud(dir / "junk.ply");
    ASSERT_FALSE(ply) << text;
    EXPECT_EQ(ply.error().code, ErrorCode::FormatError) << text;
  }
  for (const char* text :
       {"VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
        "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 3\nDATA ascii\n",
        "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA zip\n"}) {
    writeText(dir / "junk.pcd", text);
    auto pcd = readCloud(dir / "junk.pcd");
    ASSERT_FALSE(pcd) << text;
    EXPECT_EQ(pcd.error().code, ErrorCode::FormatError) << text;
  }

  writeText(dir / "noxyz.pcd",
            "VERSION 0.7\nFIELDS a b\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n"
            "DATA ascii\n1 2\n");
  auto noxyz = readCloud(dir / "noxyz.pcd");
  ASSERT_FALSE(noxyz);
  EXPECT_NE(noxyz.error().message.find("x, y, z"), std::string::npos);

  auto ext = readCloud(dir / "cloud.xyz");
  ASSERT_FALSE(ext);
  EXPECT_EQ(ext.error().code, ErrorCode::Unsupported);

  PointCloud bad;
  bad.width = 3;
  bad.height = 2;
  bad.points.resize(5);
  EXPECT_FALSE(writeCloud(dir / "bad.pcd", bad));
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.pcd"));
}

TEST(CloudIo, WritingLeavesNoTemporaryFiles) {
  TempDir dir("tmp");
  ASSERT_TRUE(writeCloud(dir / "a.pcd", organizedCloud(4, 3)));
  ASSERT_TRUE(writeCloud(dir / "a.pcd", organizedCloud(5, 3)));  // replaces
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_EQ(readCloud(dir / "a.pcd")->width, 5u);
}

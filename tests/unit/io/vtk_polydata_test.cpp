// VTK XML PolyData and its collection (src/io/vtk_polydata.h): the counts and arrays ParaView reads, doubles
// that read back exactly, a provenance comment that stays a comment, and arrays of the wrong length refused.
#include "io/vtk_polydata.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace debrisbox {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

VtkPolyData two_points_one_line() {
  VtkPolyData d;
  d.time = 0.1;
  d.x = {0.1, 1.0 / 3.0};
  d.y = {-2.5, 1e-300};
  d.lines = {{0, 1}};
  d.point_data = {VtkArray{"radius", 1, false, {0.25, 0.5}}, VtkArray{"id", 1, true, {7, 42}}};
  d.cell_data = {VtkArray{"normal_force", 1, false, {1234.5}}};
  return d;
}

TEST(VtkPolyData, WritesCountsArraysAndTheTimeValue) {
  const std::string xml = vtk_polydata_xml(two_points_one_line(), "debrisbox 0.5.0, scene box (box.json, hash ab)");
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>\n<!-- debrisbox 0.5.0, scene box (box.json, hash ab) -->\n", 0), 0u) << xml;
  EXPECT_TRUE(contains(xml, "NumberOfPoints=\"2\" NumberOfVerts=\"0\" NumberOfLines=\"1\"")) << xml;
  EXPECT_TRUE(contains(xml, "Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">0.1<")) << xml;
  EXPECT_TRUE(contains(xml, "type=\"Int64\" Name=\"id\" NumberOfComponents=\"1\" format=\"ascii\">\n          7 42\n"));
  EXPECT_TRUE(contains(xml, "type=\"Float64\" Name=\"normal_force\"")) << xml;
  EXPECT_TRUE(contains(xml, "Name=\"connectivity\" NumberOfComponents=\"1\" format=\"ascii\">\n          0 1\n"));
  EXPECT_TRUE(contains(xml, "Name=\"offsets\" NumberOfComponents=\"1\" format=\"ascii\">\n          2\n"));
}

TEST(VtkPolyData, DoublesAreTheShortestTextThatReadsBackExactly) {
  const std::string xml = vtk_polydata_xml(two_points_one_line(), "x");
  const std::size_t at = xml.find("0.3333333333333333 ");
  ASSERT_NE(at, std::string::npos) << xml;
  EXPECT_EQ(std::strtod(xml.c_str() + at, nullptr), 1.0 / 3.0);
  const std::size_t tiny = xml.find("e-300");
  ASSERT_NE(tiny, std::string::npos) << xml;
  EXPECT_EQ(std::strtod(xml.c_str() + xml.rfind(' ', tiny) + 1, nullptr), 1e-300) << xml;
}

TEST(VtkPolyData, ACommentWithDoubleDashesStaysAComment) {
  const std::string xml = vtk_polydata_xml(two_points_one_line(), "scene a--b (x-)");
  EXPECT_TRUE(contains(xml, "<!-- scene a- -b (x-) -->\n")) << xml;
  EXPECT_EQ(xml.find("--", xml.find("<!--") + 4), xml.find("-->")) << xml;
}

TEST(VtkPolyData, AnArrayOfTheWrongLengthIsRefused) {
  VtkPolyData d = two_points_one_line();
  d.point_data.push_back(VtkArray{"velocity", 3, false, {1, 2, 0}});
  try {
    vtk_polydata_xml(d, "x");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "velocity")) << e.what();
  }
}

TEST(VtkPolyData, AnEmptyStateIsAValidPiece) {
  VtkPolyData d;
  d.point_data = {VtkArray{"radius", 1, false, {}}};
  const std::string xml = vtk_polydata_xml(d, "x");
  EXPECT_TRUE(contains(xml, "NumberOfPoints=\"0\"")) << xml;
  EXPECT_TRUE(contains(xml, "</VTKFile>\n")) << xml;
}

TEST(PvdCollection, ListsEveryEntryWithItsTimestepAndPart) {
  const std::string xml = pvd_collection_xml({{0.0, 0, "disks_00000.vtp"}, {0.05, 1, "walls.vtp"}}, "prov");
  EXPECT_TRUE(contains(xml, "<!-- prov -->")) << xml;
  EXPECT_TRUE(contains(xml, "<VTKFile type=\"Collection\"")) << xml;
  EXPECT_TRUE(contains(xml, "<DataSet timestep=\"0\" part=\"0\" file=\"disks_00000.vtp\"/>\n")) << xml;
  EXPECT_TRUE(contains(xml, "<DataSet timestep=\"0.05\" part=\"1\" file=\"walls.vtp\"/>\n")) << xml;
}

}  // namespace
}  // namespace debrisbox

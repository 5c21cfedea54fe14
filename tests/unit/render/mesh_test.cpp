// The frame's geometry (render/mesh.h) against hand-computed vertices: a disk's and a capsule's quads, a
// mitred polyline joint with its square feathered ends, a feathered polygon in both orientations, a line
// thinner than the soft band, and an arrow's shaft stopping at its head. Every value here is exact in
// binary, so the comparisons are to float rounding.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "render/mesh.h"
#include "render/palette.h"

namespace debrisbox {
namespace {

constexpr Rgb kRed{200, 10, 20};
constexpr Rgb kDark{90, 5, 10};

void expect_at(const Mesh::Vertex& v, double x, double y, const char* what) {
  EXPECT_FLOAT_EQ(v.x, static_cast<float>(x)) << what;
  EXPECT_FLOAT_EQ(v.y, static_cast<float>(y)) << what;
}

// Triangles as index triples, for comparing with the expected ones.
std::vector<std::vector<std::uint32_t>> triangles(const Mesh& m) {
  std::vector<std::vector<std::uint32_t>> t;
  const auto& i = m.indices();
  for (std::size_t k = 0; k + 2 < i.size(); k += 3) t.push_back({i[k], i[k + 1], i[k + 2]});
  return t;
}

TEST(RenderMesh, DiskIsOneQuadReachingTwoFeathersPastItsRim) {
  Mesh m;
  m.clear(0.5);
  m.outlined_disk(10, 20, 4, 3, kRed, kDark);
  // Half-size 4 + 2 x 0.5 = 5 around (10, 20), counter-clockwise from the bottom left.
  const auto& v = m.vertices();
  ASSERT_EQ(v.size(), 4u);
  expect_at(v[0], 5, 15, "bottom left");
  expect_at(v[1], 15, 15, "bottom right");
  expect_at(v[2], 15, 25, "top right");
  expect_at(v[3], 5, 25, "top left");
  const float offsets[4][2] = {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_FLOAT_EQ(v[k].dx, offsets[k][0]) << k;  // what the shader measures the distance from
    EXPECT_FLOAT_EQ(v[k].dy, offsets[k][1]) << k;
    EXPECT_FLOAT_EQ(v[k].r_out, 4) << k;
    EXPECT_FLOAT_EQ(v[k].r_in, 3) << k;
    EXPECT_FLOAT_EQ(v[k].length, 0) << k;  // a disk is a capsule of length zero
    EXPECT_EQ((Rgb{v[k].r, v[k].g, v[k].b}), kRed) << k;
    EXPECT_EQ(v[k].a, 255) << k;
    EXPECT_EQ((Rgb{v[k].er, v[k].eg, v[k].eb}), kDark) << k;
  }
  EXPECT_EQ(triangles(m), (std::vector<std::vector<std::uint32_t>>{{0, 1, 2}, {0, 2, 3}}));
}

TEST(RenderMesh, CapsuleQuadIsInTheSegmentsFrame) {
  Mesh m;
  m.clear(0.5);
  m.capsule(0, 0, 0, 6, 1, kRed);  // straight up, 6 long, radius 1: the quad reaches 1 + 2 x 0.5 = 2 around it
  const auto& v = m.vertices();
  ASSERT_EQ(v.size(), 4u);
  // (along, across) = (-2, -2), (8, -2), (8, 2), (-2, 2); across is to the left of the direction (0, 1).
  expect_at(v[0], 2, -2, "behind a, right");
  expect_at(v[1], 2, 8, "past b, right");
  expect_at(v[2], -2, 8, "past b, left");
  expect_at(v[3], -2, -2, "behind a, left");
  const float frame[4][2] = {{-2, -2}, {8, -2}, {8, 2}, {-2, 2}};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_FLOAT_EQ(v[k].dx, frame[k][0]) << k;
    EXPECT_FLOAT_EQ(v[k].dy, frame[k][1]) << k;
    EXPECT_FLOAT_EQ(v[k].r_out, 1) << k;
    EXPECT_FLOAT_EQ(v[k].r_in, 1) << k;  // no outline: the fill colour throughout
    EXPECT_FLOAT_EQ(v[k].length, 6) << k;
  }
}

TEST(RenderMesh, PolylineJointIsMitredAndOpenEndsAreFeatheredSquare) {
  // Along +x, then a right angle up +y: width 4 (half 2), feather 0.5, so the rails lie 2 ± 0.5 either side.
  Mesh m;
  m.clear(0.5);
  m.polyline({{0, 0}, {10, 0}, {10, 10}}, 4, kRed, false);
  const auto& v = m.vertices();
  ASSERT_EQ(v.size(), 12u);  // four rails at each of the three points
  // The start: the rails pulled back by the feather (outer ones) or pushed in by it (inner ones) along -x.
  expect_at(v[0], -0.5, -2.5, "start, outer right");
  expect_at(v[1], 0.5, -1.5, "start, inner right");
  expect_at(v[2], 0.5, 1.5, "start, inner left");
  expect_at(v[3], -0.5, 2.5, "start, outer left");
  // The joint: the mitre (1, -1) times 2.5 and 1.5 either side, so that both pieces share these four points
  // (the edges of the band meet at (12, -2) outside the corner and (8, 2) inside it).
  expect_at(v[4], 12.5, -2.5, "joint, outer right");
  expect_at(v[5], 11.5, -1.5, "joint, inner right");
  expect_at(v[6], 8.5, 1.5, "joint, inner left");
  expect_at(v[7], 7.5, 2.5, "joint, outer left");
  // The end, along +y.
  expect_at(v[8], 12.5, 10.5, "end, outer right");
  expect_at(v[9], 11.5, 9.5, "end, inner right");
  expect_at(v[10], 8.5, 9.5, "end, inner left");
  expect_at(v[11], 7.5, 10.5, "end, outer left");
  for (std::size_t k = 0; k < v.size(); ++k) {
    EXPECT_EQ(v[k].a, k % 4 == 0 || k % 4 == 3 ? 0 : 255) << k;  // alpha falls to zero on the outer rails
    EXPECT_EQ(v[k].r_out, Mesh::kNoDisk) << k;                   // the shader leaves straight edges alone
  }
  // Three strips per piece between the rails of its two points, then the two end caps.
  const std::vector<std::vector<std::uint32_t>> expected = {
      {0, 4, 5}, {0, 5, 1}, {1, 5, 6},  {1, 6, 2},   {2, 6, 7},  {2, 7, 3},   {4, 8, 9},  {4, 9, 5},
      {5, 9, 10}, {5, 10, 6}, {6, 10, 11}, {6, 11, 7}, {0, 1, 2}, {0, 2, 3}, {8, 9, 10}, {8, 10, 11}};
  EXPECT_EQ(triangles(m), expected);
}

TEST(RenderMesh, ClosedPolylineJoinsItsLastPointToItsFirst) {
  Mesh m;
  m.clear(0.5);
  m.polyline({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 4, kRed, true);
  const auto& v = m.vertices();
  ASSERT_EQ(v.size(), 16u);
  // The first point is a mitred corner like the others (mitre (-1, -1) at the square's bottom left), no cap.
  expect_at(v[0], -2.5, -2.5, "corner, outside, alpha 0");
  expect_at(v[1], -1.5, -1.5, "corner, outside, full alpha");
  expect_at(v[2], 1.5, 1.5, "corner, inside, full alpha");
  expect_at(v[3], 2.5, 2.5, "corner, inside, alpha 0");
  EXPECT_EQ(m.indices().size(), 4u * 6u * 3u);  // four pieces of six triangles
}

TEST(RenderMesh, PolygonIsInsetAndFeatheredByHalfTheBandInEitherOrientation) {
  for (bool ccw : {true, false}) {
    const Mesh::Point square_ccw[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    const Mesh::Point square_cw[4] = {{0, 0}, {0, 10}, {10, 10}, {10, 0}};
    Mesh m;
    m.clear(0.5);
    m.polygon(ccw ? square_ccw : square_cw, 4, kRed);
    const auto& v = m.vertices();
    ASSERT_EQ(v.size(), 8u) << ccw;
    // Each corner: inside by 0.5 along both edges at full alpha, outside by as much at zero.
    expect_at(v[0], 0.5, 0.5, "first corner, inner");
    expect_at(v[1], -0.5, -0.5, "first corner, outer");
    expect_at(v[4], 9.5, 9.5, "opposite corner, inner");
    expect_at(v[5], 10.5, 10.5, "opposite corner, outer");
    for (std::size_t k = 0; k < v.size(); ++k) EXPECT_EQ(v[k].a, k % 2 == 0 ? 255 : 0) << ccw << " " << k;
    EXPECT_EQ(m.indices().size(), (2u + 8u) * 3u) << ccw;  // a fan of two, and two per edge of the band
  }
}

TEST(RenderMesh, ALineThinnerThanTheBandIsWidenedToItAndFainter) {
  Mesh m;
  m.clear(0.5);
  m.polyline({{0, 0}, {10, 0}}, 0.5, kRed, false);  // half the band's width 1
  const auto& v = m.vertices();
  ASSERT_EQ(v.size(), 8u);
  // Drawn 1 wide: the inner rails meet on the centre line, the outer ones 1 away; alpha 255 x 0.5, rounded.
  expect_at(v[4], 10.5, -1, "end, outer right");
  expect_at(v[5], 9.5, 0, "end, inner right");
  expect_at(v[6], 9.5, 0, "end, inner left");
  expect_at(v[7], 10.5, 1, "end, outer left");
  EXPECT_EQ(v[5].a, 128);
  EXPECT_EQ(v[4].a, 0);
}

TEST(RenderMesh, ArrowShaftStopsWhereItsHeadBegins) {
  Mesh m;
  m.clear(0.5);
  m.arrow(0, 0, 20, 0, 2, 10, kRed);  // the head is limited to 0.35 x 20 = 7
  const auto& v = m.vertices();
  ASSERT_EQ(v.size(), 4u + 6u);  // the shaft's quad, then the head's feathered triangle
  EXPECT_FLOAT_EQ(v[0].length, 13);
  EXPECT_FLOAT_EQ(v[0].r_out, 1);
  // The head's corners, inset: its tip is (20, 0), its base at x = 13, 0.45 x 7 = 3.15 either side.
  EXPECT_LT(v[4].x, 20);
  EXPECT_GT(v[5].x, 20);
  EXPECT_FLOAT_EQ(v[4].y, 0);
  EXPECT_FLOAT_EQ(v[5].y, 0);
  EXPECT_EQ(m.indices().size(), (2u + 1u + 6u) * 3u);
  // A zero-length arrow draws nothing; clear() empties the mesh.
  m.arrow(5, 5, 5, 5, 2, 10, kRed);
  EXPECT_EQ(v.size(), 10u);
  m.clear(0.5);
  EXPECT_TRUE(m.vertices().empty());
  EXPECT_TRUE(m.indices().empty());
}

}  // namespace
}  // namespace debrisbox

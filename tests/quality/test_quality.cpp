#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <utility>
#include <vector>

#include "mixquad/quality.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// A mesh holding one cell with the given counter-clockwise corners.
mixquad::Mesh one_cell(std::initializer_list<std::pair<double, double>> corners) {
  mixquad::Mesh mesh;
  std::vector<std::uint32_t> nodes;
  for (const auto& [x, y] : corners) nodes.push_back(mesh.add_node(x, y));
  mesh.add_cell(nodes.begin(), nodes.end(), 0, 0);
  return mesh;
}

}  // namespace

TEST(Quality, UnitSquare) {
  const mixquad::Mesh m = one_cell({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_DOUBLE_EQ(mixquad::cell_signed_area(m, 0), 1.0);
  EXPECT_DOUBLE_EQ(mixquad::cell_min_angle_deg(m, 0), 90.0);
  EXPECT_DOUBLE_EQ(mixquad::cell_max_angle_deg(m, 0), 90.0);
  EXPECT_DOUBLE_EQ(mixquad::cell_scaled_jacobian(m, 0), 1.0);
}

TEST(Quality, EquilateralTriangle) {
  const mixquad::Mesh m = one_cell({{0, 0}, {2, 0}, {1, std::sqrt(3.0)}});
  EXPECT_NEAR(mixquad::cell_signed_area(m, 0), std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(mixquad::cell_min_angle_deg(m, 0), 60.0, 1e-12);
  EXPECT_NEAR(mixquad::cell_max_angle_deg(m, 0), 60.0, 1e-12);
  EXPECT_NEAR(mixquad::cell_scaled_jacobian(m, 0), 1.0, 1e-12);
}

TEST(Quality, RightTriangleUsesTheVerdictScaling) {
  const mixquad::Mesh m = one_cell({{0, 0}, {1, 0}, {0, 1}});
  EXPECT_NEAR(mixquad::cell_min_angle_deg(m, 0), 45.0, 1e-12);
  EXPECT_NEAR(mixquad::cell_max_angle_deg(m, 0), 90.0, 1e-12);
  EXPECT_NEAR(mixquad::cell_scaled_jacobian(m, 0), std::sqrt(0.5) * 2.0 / std::sqrt(3.0), 1e-12);
}

TEST(Quality, NonConvexQuad) {
  // A dart: the corner at (2, 1) is reflex.
  const mixquad::Mesh m = one_cell({{0, 0}, {2, 1}, {4, 0}, {2, 4}});
  EXPECT_GT(mixquad::cell_signed_area(m, 0), 0.0);
  EXPECT_LT(mixquad::cell_scaled_jacobian(m, 0), 0.0);
  EXPECT_GT(mixquad::cell_max_angle_deg(m, 0), 180.0);
}

TEST(Quality, ClockwiseCellIsInverted) {
  const mixquad::Mesh m = one_cell({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  EXPECT_DOUBLE_EQ(mixquad::cell_signed_area(m, 0), -1.0);
  EXPECT_DOUBLE_EQ(mixquad::cell_scaled_jacobian(m, 0), -1.0);
}

TEST(Quality, RegularPentagon) {
  mixquad::Mesh m;
  std::vector<std::uint32_t> nodes;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * kPi * k / 5.0;
    nodes.push_back(m.add_node(std::cos(a), std::sin(a)));
  }
  m.add_cell(nodes.begin(), nodes.end(), 0, 0);
  EXPECT_EQ(m.cell_type(0), mixquad::CellType::Polygon);
  EXPECT_NEAR(mixquad::cell_min_angle_deg(m, 0), 108.0, 1e-12);
  EXPECT_NEAR(mixquad::cell_scaled_jacobian(m, 0), std::sin(108.0 * kPi / 180.0), 1e-12);
}

TEST(Quality, DegenerateEdgeGivesZeroNotNan) {
  const mixquad::Mesh m = one_cell({{0, 0}, {1, 0}, {1, 0}, {0, 1}});
  EXPECT_EQ(mixquad::cell_scaled_jacobian(m, 0), 0.0);
  EXPECT_FALSE(std::isnan(mixquad::cell_min_angle_deg(m, 0)));
}

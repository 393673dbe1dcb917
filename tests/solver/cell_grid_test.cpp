// The cell grid of the neighbour search against hand-counted cells: points inside the
// limits land in the cell their coordinates say, points flung far outside (farther
// than an int counts cells) land in the edge cells, and the grid stays the limits' size.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "tbmdem/engine/neighbour_search.hpp"

namespace cell_grid_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;

namespace {

// Cells of edge 1 m over the limit box [0, 4] × [0, 2] × [0, 1]: 5 × 3 × 2 cells (the
// box's far faces get a cell of their own), numbered with the longest axis (x) slowest:
// cell (i, j, k) = (i · 3 + j) · 2 + k.
std::uint32_t cell(int i, int j, int k) { return std::uint32_t((i * 3 + j) * 2 + k); }

TEST(CellGrid, PointsFarOutsideTheLimitsLandInTheEdgeCells) {
  // Two corners of the box fix its extent; then an inside point, and two points 1e15 m
  // out (1e15 cells: beyond any int), one on each side.
  const std::vector<double> x = {0.0, 4.0, 2.5, 1e15, -1e15};
  const std::vector<double> y = {0.0, 2.0, 1.5, 1.0, -1e15};
  const std::vector<double> z = {0.0, 1.0, 0.5, 1e15, 0.5};
  CellGrid grid;
  grid.limit_to({0.0, 0.0, 0.0}, {4.0, 2.0, 1.0});
  grid.build(x.data(), y.data(), z.data(), x.size(), 1.0);

  EXPECT_EQ(grid.cells(), 5u * 3u * 2u);  // the limits', not the far points' box
  EXPECT_EQ(grid.cell_of_particle(0), cell(0, 0, 0));
  EXPECT_EQ(grid.cell_of_particle(1), cell(4, 2, 1));
  EXPECT_EQ(grid.cell_of_particle(2), cell(2, 1, 0));
  EXPECT_EQ(grid.cell_of_particle(3), cell(4, 1, 1));  // clamped to the far x and z faces
  EXPECT_EQ(grid.cell_of_particle(4), cell(0, 0, 0));  // clamped to the near x and y faces

  // Every point is in the order exactly once, and the edge cell's neighbours hold both
  // the corner point and the far point binned with it.
  std::vector<int> seen(x.size(), 0);
  for (std::uint32_t slot : grid.order()) ++seen[slot];
  for (int s : seen) EXPECT_EQ(s, 1);
  std::vector<std::uint32_t> near;
  grid.for_each_near(cell(0, 0, 0), [&](std::uint32_t slot) { near.push_back(slot); });
  EXPECT_EQ(near, (std::vector<std::uint32_t>{0, 4}));
}

}  // namespace

}  // namespace cell_grid_test

// The exact Euclidean distance transform of a binary grid (Felzenszwalb & Huttenlocher 2012):
// for every cell, the distance from its centre to the nearest occupied cell's centre. The car's
// occupancy grid keeps its clearance bounds on it; any robot with a raster of obstacles can.
#pragma once

#include <cstdint>
#include <span>

#include "mhs/search/page_buffer.hpp"

namespace mhs::robot {

/// For each cell of the row-major `width` x `height` grid, the distance in cells to the nearest
/// cell whose `occupied` entry is not 0 (0 on such cells), times `scale`, rounded down when
/// stored as float so that bounds built on it stay conservative. With no occupied cell at all,
/// every cell reads `scale * (width + height)`, rounded down the same way. O(cells). The
/// buffer is written whole at once, so it comes in huge pages where the kernel allows them.
page_buffer<float> euclidean_distance_transform(std::span<const std::uint8_t> occupied, int width,
                                                int height, double scale);

} // namespace mhs::robot

// SBPL's planar-arm files (EnvironmentROBARM .cfg): the world size in metres and cells, the base
// column, N link lengths (any N), the start angles in degrees and the end effector's goal cell,
// then the occupancy rows (0 free, anything else blocked). Errors are input_error
// "FILE: line N: ...".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mhs::arm {

struct arm_environment {
  std::string source;
  double width_m = 0, height_m = 0;
  int width = 0, height = 0;   ///< cells
  double cell = 1.0;           ///< metres per cell
  int base_x = 0;              ///< the base is at the centre of cell (base_x, height - 1)
  std::vector<double> link_lengths; ///< metres
  std::vector<double> start_angles; ///< radians, absolute (each from the x axis)
  int goal_x = 0, goal_y = 0;  ///< the end effector's goal cell
  std::vector<std::uint8_t> blocked; ///< row-major, row 0 = the file's first row

  bool is_blocked(int x, int y) const {
    return x < 0 || y < 0 || x >= width || y >= height ||
           blocked[static_cast<std::size_t>(y) * width + x] != 0;
  }
};

arm_environment parse_robarm(const std::string& text, const std::string& name);
arm_environment load_robarm(const std::string& path);

} // namespace mhs::arm

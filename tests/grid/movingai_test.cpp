// MovingAI loaders: the real files, their quirks (CRLF, blank lines, tabs or spaces,
// "version 1.0"), and one-line errors for malformed input.
#include <gtest/gtest.h>

#include "../expect_input_error.hpp"
#include "mhs/common/input_error.hpp"
#include "mhs/grid/movingai.hpp"

namespace {

const std::string data = std::string(MHS_DATA_DIR) + "/movingai/";

TEST(MovingAi, LoadsEveryShippedMapAndScenario) {
  for (const char* name : {"arena", "den312d", "Boston_0_256", "Berlin_0_256", "brc202d",
                           "8room_000", "maze512-32-9", "random512-40-5"}) {
    const auto map = mhs::grid::load_movingai_map(data + name + ".map");
    const auto scen = mhs::grid::load_movingai_scen(data + name + ".map.scen", &map);
    EXPECT_GT(scen.size(), 100u) << name;
    EXPECT_EQ(scen.front().map, std::string(name) + ".map");
  }
}

TEST(MovingAi, ShippedSizes) {
  const auto den = mhs::grid::load_movingai_map(data + "den312d.map");
  EXPECT_EQ(den.width, 65);
  EXPECT_EQ(den.height, 81);
  const auto brc = mhs::grid::load_movingai_map(data + "brc202d.map");
  EXPECT_EQ(brc.width, 530);
  EXPECT_EQ(brc.height, 481);
}

TEST(MovingAi, CrlfBlankLinesAndVersionOnePointZero) {
  const auto m = mhs::grid::parse_movingai_map(
      "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.@.\r\n\r\nT..\r\n", "m");
  EXPECT_EQ(m.width, 3);
  EXPECT_FALSE(m.free(1, 0));
  EXPECT_FALSE(m.free(0, 1));
  EXPECT_TRUE(m.free(2, 1));
  const auto s = mhs::grid::parse_movingai_scen("version 1.0\n\n0 m.map 3 2 0 0 2 1 2.41421\r\n"
                                                "0\tmaps/x/m.map\t3\t2\t2\t1\t0\t0\t2.41421\n",
                                                "s", &m);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].map, "m.map");
  EXPECT_DOUBLE_EQ(s[0].optimal, 2.41421);
}

TEST(MovingAi, BadInputGivesOneLineErrors) {
  using mhs::grid::parse_movingai_map;
  using mhs::grid::parse_movingai_scen;
  expect_input_error(
      [] { parse_movingai_map("type octile\nheight 3\nwidth 2\nmap\n..\n..\n", "lie.map"); },
      {"lie.map: map has 2 rows, header says height 3"});
  expect_input_error(
      [] { parse_movingai_map("type octile\nheight 1\nwidth 3\nmap\n..\n", "w.map"); },
      {"w.map: line 5: row has 2 cells"});
  expect_input_error(
      [] { parse_movingai_map("type octile\nheight 1\nwidth 2\nmap\n.x\n", "t.map"); },
      {"unknown terrain character 'x'"});
  expect_input_error([] { parse_movingai_map("", "e.map"); }, {"e.map: missing height or width"});
  expect_input_error([] { mhs::grid::load_movingai_map("/nonexistent/file.map"); },
                     {"cannot open file"});
  const auto m = parse_movingai_map("type octile\nheight 2\nwidth 2\nmap\n.@\n..\n", "m");
  expect_input_error([&] { parse_movingai_scen("version 1\n0 m 2 2 0 0 5 5 1\n", "off.scen", &m); },
                     {"off.scen: line 2: start or goal off the map"});
  expect_input_error(
      [&] { parse_movingai_scen("version 1\n0 m 2 2 0 0 1 0 1\n", "wall.scen", &m); },
      {"start or goal on a blocked cell"});
  expect_input_error(
      [&] { parse_movingai_scen("version 1\n0 m 3 2 0 0 1 1 1\n", "size.scen", &m); },
      {"differs from the map's 2x2"});
  expect_input_error([&] { parse_movingai_scen("version 2\n", "v.scen", &m); },
                     {"expected 'version 1'"});
  expect_input_error([&] { parse_movingai_scen("version 1\n0 m 2 2 0 0 1\n", "f.scen", &m); },
                     {"expected 9 fields"});
}

} // namespace

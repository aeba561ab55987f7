// libFuzzer targets for the input parsers. Built once per parser (MHS_FUZZ_TARGET selects it);
// every input must either parse or throw mhs::input_error, never crash, hang or leak.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mhs/common/input_error.hpp"
#include "mhs/arm/robarm.hpp"
#include "mhs/grid/movingai.hpp"
#include "mhs/lattice/environment.hpp"
#include "mhs/lattice/primitives.hpp"
#include "mhs/parking/scenario.hpp"
#include "mhs/parking/sweep.hpp"
#include "mhs/parking/vehicle.hpp"
#include "mhs/puzzle/instances.hpp"
#include "mhs/robot/costmap.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
#if MHS_FUZZ_TARGET == 1
    (void)mhs::parking::parse_tpcap(text, "fuzz.csv");
#elif MHS_FUZZ_TARGET == 2
    // A map, then optionally "---scen---" and a scenario list checked against it.
    const auto cut = text.find("---scen---");
    const auto map = mhs::grid::parse_movingai_map(text.substr(0, cut), "fuzz.map");
    if (cut != std::string::npos)
      (void)mhs::grid::parse_movingai_scen(text.substr(cut + 10), "fuzz.scen", &map);
#elif MHS_FUZZ_TARGET == 3
    (void)mhs::puzzle::parse_instances(text, "fuzz.txt");
#elif MHS_FUZZ_TARGET == 4
    (void)mhs::parking::parse_vehicle_json(text, "fuzz.json");
#elif MHS_FUZZ_TARGET == 5
    (void)mhs::lattice::parse_mprim(text, "fuzz.mprim");
#elif MHS_FUZZ_TARGET == 6
    (void)mhs::lattice::parse_nav2_lattice(text, "fuzz.json");
#elif MHS_FUZZ_TARGET == 7
    (void)mhs::lattice::parse_sbpl_environment(text, "fuzz.cfg");
#elif MHS_FUZZ_TARGET == 8
    // A map_server YAML, "---pgm---", then the image's bytes.
    const auto cut = text.find("---pgm---");
    if (cut != std::string::npos)
      (void)mhs::robot::parse_ros_map(text.substr(0, cut), "fuzz.yaml", text.substr(cut + 9), "fuzz.pgm");
#elif MHS_FUZZ_TARGET == 9
    (void)mhs::arm::parse_robarm(text, "fuzz.cfg");
#elif MHS_FUZZ_TARGET == 10
    // Shard records of mhs bench sweep --shard, separated by "---shard---", merged.
    std::vector<mhs::parking::shard_record> records;
    for (std::size_t at = 0;;) {
      const auto cut = text.find("---shard---", at);
      records.push_back({"fuzz" + std::to_string(records.size()) + ".json", text.substr(at, cut - at)});
      if (cut == std::string::npos) break;
      at = cut + 11;
    }
    (void)mhs::parking::merge_shards(records);
#endif
  } catch (const mhs::input_error&) {
  }
  return 0;
}

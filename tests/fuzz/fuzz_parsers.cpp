// libFuzzer targets for the input parsers. Built once per parser (MHS_FUZZ_TARGET selects it);
// every input must either parse or throw mhs::input_error, never crash, hang or leak.
#include <cstddef>
#include <cstdint>
#include <string>

#include "mhs/common/input_error.hpp"
#include "mhs/grid/movingai.hpp"
#include "mhs/parking/scenario.hpp"
#include "mhs/parking/vehicle.hpp"
#include "mhs/puzzle/instances.hpp"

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
#endif
  } catch (const mhs::input_error&) {
  }
  return 0;
}

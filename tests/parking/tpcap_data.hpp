// The 20 TPCAP cases copied into tests/data (see its SOURCE.md), by number.
#pragma once

#include <string>

#include "mhs/parking/scenario.hpp"

inline mhs::parking::scenario tpcap_case(int i) {
  return mhs::parking::load_tpcap(std::string(MHS_DATA_DIR) + "/tpcap/Case" + std::to_string(i) +
                                  ".csv");
}

// mhs lot: writes a generated parking lot as one TPCAP CSV per slot and use case, plus a manifest.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "mhs/common/input_error.hpp"
#include "mhs/parking/lot.hpp"

namespace mhs::app {

namespace {

struct lot_args {
  std::string layout = "parallel", vehicle = "tpcap", out_dir;
  parking::lot_options options;
};

int run_lot(lot_args& a) {
  a.options.layout =
      a.layout == "parallel" ? parking::lot_layout::parallel : parking::lot_layout::perpendicular;
  const auto v = parking::load_vehicle(a.vehicle);
  const auto cases = parking::generate_lot(a.options, v);
  std::error_code ec;
  std::filesystem::create_directories(a.out_dir, ec);
  if (ec)
    throw make_input_error(a.out_dir, 0,
                           "cannot create the output directory (" + ec.message() + ")");
  const auto path = [&](const std::string& file) {
    return (std::filesystem::path(a.out_dir) / file).string();
  };
  // The manifest: one row per case, in slot order.
  std::string manifest = "file,layout,use,slot,row,around_island\n";
  for (const auto& c : cases) {
    write_file(path(c.name + ".csv"), parking::tpcap_csv(c));
    manifest += c.name + ".csv," + to_string(c.layout) + "," + to_string(c.use) + "," +
                std::to_string(c.slot) + "," + c.row + "," + (c.around_island ? "1" : "0") + "\n";
  }
  write_file(path("manifest.csv"), manifest);
  std::cerr << "mhs lot: " << cases.size() << " cases (" << a.options.slots
            << " slots, enter and exit) in " << a.out_dir << "\n";
  return 0;
}

} // namespace

command add_lot_command(CLI::App& app) {
  auto a = std::make_shared<lot_args>();
  CLI::App* cmd =
      app.add_subcommand("lot", "write a parking lot as TPCAP cases (enter and exit per slot)");
  cmd->add_option("--layout", a->layout, "parallel | perpendicular")
      ->check(CLI::IsMember({"parallel", "perpendicular"}));
  cmd->add_option("--slots", a->options.slots, "number of slots (default 28)")
      ->check(CLI::Range(1, 400));
  add_number(*cmd, "--aisle", a->options.aisle, 3.0, 30.0,
             "lane width, metres (default 6 parallel, 7 perpendicular)");
  cmd->add_option("--vehicle", a->vehicle, "tpcap | leon | FILE.json (slot sizes follow the car)");
  cmd->add_option("--out", a->out_dir, "output directory")->required();
  return [a] { return run_lot(*a); };
}

} // namespace mhs::app

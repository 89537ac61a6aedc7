// rheomap report DIR: DIR/report.html for a run or a sweep folder (maps/report/report.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "maps/report/report.hpp"

namespace rheomap {

void add_report_command(CLI::App& app, const std::string& made_by) {
  auto dir = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "report", "Write DIR/report.html: one self-contained page for a run or a sweep (pictures, movie, summary, the map "
                "with each cell linking to its point's page); draw the pictures first (render, map)");
  cmd->add_option("dir", *dir, "Run or sweep folder")->required();
  cmd->callback([dir, made_by] {
    try {
      std::printf("%s\n", write_report(*dir, {made_by, ""}).string().c_str());
      set_exit_code(0);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rheomap report: %s\n", e.what());
      set_exit_code(2);
    }
  });
}

}  // namespace rheomap

// rheomap: the one command-line program. Exit codes: 0 ok, 1 usage, 2 bad input, 3 failed run.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "render/image.hpp"

namespace rheomap {
extern const char* const kBuildVersion;  // app/version.cmake: the project version and the commit
}

namespace {
// The command as a shell would take it back: words with spaces or quotes in single quotes.
std::string command_line(int argc, char** argv) {
  std::string s;
  for (int k = 0; k < argc; ++k) {
    std::string w = k == 0 ? "rheomap" : argv[k];
    if (w.find_first_of(" \"'$") != std::string::npos) {
      std::string q = "'";
      for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      w = q + "'";
    }
    s += (k ? " " : "") + w;
  }
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rheomap: granular-damper simulation, fields and phase maps"};
  app.require_subcommand(1);
  rheomap::add_run_command(app);
  rheomap::add_scene_keys_command(app);
  rheomap::add_render_command(app);
  rheomap::add_analyze_command(app);
  rheomap::add_sweep_commands(app);
  rheomap::add_accuracy_command(app);
  rheomap::add_frf_command(app);
  const std::string version = std::string("rheomap ") + rheomap::kBuildVersion, command = command_line(argc, argv);
  rheomap::add_report_command(app, "Made by " + version + ": " + command);
  app.set_version_flag("--version", version);
  rheomap::render::set_png_provenance(version, command);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // --help is 0; any other misuse of the command line is 1
  } catch (const std::exception& e) {
    // What a command did not expect (a file it cannot write): said, never an abort.
    std::fprintf(stderr, "rheomap: %s\n", e.what());
    return 3;
  }
  return rheomap::exit_code();
}

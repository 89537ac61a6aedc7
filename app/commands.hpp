#pragma once
// The sub-commands; each registers itself on the CLI and sets the exit code.
#include <CLI/CLI.hpp>
#include <string>

namespace rheomap {

void add_run_command(CLI::App& app);
void add_scene_keys_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_analyze_command(CLI::App& app);
void add_sweep_commands(CLI::App& app);
void add_accuracy_command(CLI::App& app);
void add_frf_command(CLI::App& app);
// made_by: what every page's foot says (the version and the command).
void add_report_command(CLI::App& app, const std::string& made_by);
int exit_code();
void set_exit_code(int code);

}  // namespace rheomap

#pragma once
// The sub-commands; each registers itself on the CLI and sets the exit code.
#include <CLI/CLI.hpp>

namespace rheomap {

void add_run_command(CLI::App& app);
void add_scene_keys_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_analyze_command(CLI::App& app);
void add_sweep_commands(CLI::App& app);
void add_accuracy_command(CLI::App& app);
int exit_code();
void set_exit_code(int code);

}  // namespace rheomap

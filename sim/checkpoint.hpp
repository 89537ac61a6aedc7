#pragma once
// A run's whole state between two steps, written now and then while it drives, so that
// `rheomap run --resume DIR` continues bit for bit where a killed run stopped.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/drive_loop.hpp"
#include "sim/run.hpp"
#include "sim/run_file.hpp"
#include "sim/scene.hpp"
#include "sim/system.hpp"

namespace rheomap {

// A run folder's checkpoint: DIR/checkpoint.bin.
inline std::filesystem::path checkpoint_path(const std::filesystem::path& run_dir) { return run_dir / "checkpoint.bin"; }

// Written aside and renamed into place: a kill while writing leaves the previous checkpoint.
void write_checkpoint(const std::string& path, const Scene& s, const System& sys, const DriveLoop& loop, const RunResult& r);
// The System (from make_system for the scene, then the saved state), the loop and the result so far.
// Throws CheckpointError naming the file when it is missing or another scene's, version's or time
// step's; CheckpointDamaged when its checksum fails or what it holds is not a state of the scene.
System read_checkpoint(const std::string& path, const Scene& s, double dt_s, DriveLoop& loop, RunResult& r);

// The checksum a checkpoint ends with (8 bytes, little-endian), over every byte before it.
std::uint64_t checkpoint_checksum(std::string_view body);
// The bytes a checkpoint of this scene and step starts with (its magic and identity), before the
// state: for tools that take a state apart from its run (the fuzz target).
std::string checkpoint_header(const Scene& s, double dt_s);

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Not the faithful record of a run: a run resuming from it sets it aside and starts afresh.
struct CheckpointDamaged : CheckpointError {
  using CheckpointError::CheckpointError;
};

}  // namespace rheomap

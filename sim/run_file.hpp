#pragma once
// run.h5 (docs/design.md section 5): particle frames, the container, the energy
// ledger per sample and per drive cycle; flushed after every frame so a killed
// run leaves a readable file.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/energy_ledger.hpp"
#include "sim/h5.hpp"

namespace rheomap {

// A run folder's files: DIR/run.h5 and its ParaView sidecar DIR/run.xdmf.
inline std::filesystem::path run_file_path(const std::filesystem::path& run_dir) { return run_dir / "run.h5"; }
inline std::filesystem::path xdmf_path(const std::filesystem::path& run_dir) { return run_dir / "run.xdmf"; }

struct RunFileHeader {
  std::string scene_text;
  std::string scene_source;     // the scene file it came from (what --resume reports)
  std::string scene_file_text;  // that file's text, and the overrides: the scene to the last bit
  std::vector<std::string> scene_overrides;
  std::string version;
  double dt_s = 0;
  double amplitude_m = 0;
  double frequency_hz = 0;
  int frames_per_cycle = 0;
  double record_start_s = 0;
  double drive_start_s = 0;  // the drive's phase is 2 pi f t; cycle c spans drive_start + [c, c+1] / f
  bool rotation = false;
  std::vector<double> radius_m;  // in input order
};

struct EnergySample {
  double t_s, container_z_m, container_vz_m_s;
  StoredEnergy stored;
  EnergyLedger ledger;  // cumulative since the drive started
};

struct CycleRecord {
  int index = 0;
  double t_start_s = 0;
  double wall_work_J = 0, normal_damping_J = 0, tangential_damping_J = 0, sliding_J = 0, rolling_J = 0;
  double max_overlap_over_d = 0;
  // The floor's smallest force on the bed over the cycle (each an energy sample's mean), over the
  // bed's weight: 0 when the bed flew.
  double min_floor_force_over_weight = 0;
  // A host's motion over the cycle, fitted (sim/harmonic_fit.hpp): amplitude and lag; 0 without a host.
  double host_amplitude_m = 0, host_lag_rad = 0;
  double dissipated_J() const { return normal_damping_J + tangential_damping_J + sliding_J + rolling_J; }
};

// Rows of run.h5's three kinds of series: what a checkpoint records, to cut a resumed file back to.
struct RunFileRows {
  hsize_t frames = 0, energy = 0, cycles = 0;
};

class RunFileWriter {
 public:
  RunFileWriter(const std::string& path, const RunFileHeader& h);
  // An existing run.h5, cut back to `rows` and appended to from there (rheomap run --resume).
  RunFileWriter(const std::string& path, bool rotation, const RunFileRows& rows);
  // Positions, velocities (and angular velocities when rotation is on): N x 3, input order.
  void append_frame(double t_s, double box_z_m, double box_vz_m_s, const std::vector<float>& position,
                    const std::vector<float>& velocity, const std::vector<float>& angular_velocity);
  void append_energy(const EnergySample& e);
  void append_cycle(const CycleRecord& c);
  // Where the recording starts, once run control has moved the run's end.
  void set_record_start(double t_s);
  void flush();
  hsize_t frames() const { return time_.rows(); }
  RunFileRows rows() const { return {time_.rows(), energy_.front().second.rows(), cycles_.front().second.rows()}; }

 private:
  h5::Handle file_;
  h5::Series time_, box_z_, box_vz_, position_, velocity_, angular_;
  std::vector<std::pair<std::string, h5::Series>> energy_;
  h5::Series wall_work_by_wall_, wall_impulse_;
  std::vector<std::pair<std::string, h5::Series>> cycles_;
  bool rotation_;
};

void write_xdmf(const std::string& path, const std::string& h5_name, const std::vector<double>& times, std::size_t n_particles,
                bool rotation);

// The scene a run file was written for, as given (its file's text, source and overrides): what
// `run --resume` reloads to the last bit. Throws h5::Error when the file lacks them.
struct RunFileScene {
  std::string source, file_text;
  std::vector<std::string> overrides;
};
RunFileScene read_run_file_scene(const std::string& path);

}  // namespace rheomap

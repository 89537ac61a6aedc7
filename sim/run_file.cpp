#include "sim/run_file.hpp"

#include <fstream>
#include <sstream>

namespace rheomap {
namespace {
const char* kEnergyNames[] = {"time_s",           "container_z_m",        "container_vz_m_s", "kinetic_J",
                              "rotational_J",     "gravitational_J",      "elastic_J",        "wall_work_J",
                              "normal_damping_J", "tangential_damping_J", "sliding_J",        "rolling_J"};
const char* kCycleNames[] = {"index",     "t_start_s", "wall_work_J",        "normal_damping_J",           "tangential_damping_J",
                             "sliding_J", "rolling_J", "max_overlap_over_d", "min_floor_force_over_weight",
                             "host_amplitude_m", "host_lag_rad"};
}  // namespace

RunFileWriter::RunFileWriter(const std::string& path, const RunFileHeader& h) : rotation_(h.rotation) {
  file_ = h5::create_file(path);
  h5::write_string_attribute(file_, "scene", h.scene_text);
  h5::write_string_attribute(file_, "scene_source", h.scene_source);
  h5::write_string_attribute(file_, "scene_file_text", h.scene_file_text);
  std::string overrides;  // one a line (a TOML value holds no newline)
  for (const auto& o : h.scene_overrides) overrides += o + "\n";
  h5::write_string_attribute(file_, "scene_overrides", overrides);
  h5::write_string_attribute(file_, "version", h.version);
  h5::write_double_attribute(file_, "dt_s", h.dt_s);
  h5::write_double_attribute(file_, "amplitude_m", h.amplitude_m);
  h5::write_double_attribute(file_, "frequency_hz", h.frequency_hz);
  h5::write_double_attribute(file_, "frames_per_cycle", h.frames_per_cycle);
  h5::write_double_attribute(file_, "record_start_s", h.record_start_s);
  h5::write_double_attribute(file_, "drive_start_s", h.drive_start_s);
  const hsize_t n = h.radius_m.size();
  // One frame a chunk: a compressed chunk that grew would be rewritten at a new address at each
  // flush, and a kill mid-flush could leave the index pointing at reused space, losing every
  // frame in it; a chunk written once is never moved.
  const hsize_t chunk = 1;
  auto f64 = [&](hid_t parent, const char* name) {
    return h5::Series(parent, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {}, 256, false);
  };
  time_ = f64(file_, "time");
  h5::Handle container = h5::create_group(file_, "container");
  box_z_ = f64(container, "z");
  box_vz_ = f64(container, "vz");
  h5::Handle particles = h5::create_group(file_, "particles");
  h5::write_array(particles, "radius", h.radius_m, {n});
  auto frames = [&](const char* name) {
    return h5::Series(particles, name, H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, {n, 3}, chunk, true);
  };
  position_ = frames("position");
  velocity_ = frames("velocity");
  if (rotation_) angular_ = frames("angular_velocity");
  h5::Handle energy = h5::create_group(file_, "energy");
  for (const char* name : kEnergyNames) energy_.emplace_back(name, f64(energy, name));
  wall_work_by_wall_ = h5::Series(energy, "wall_work_by_wall_J", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {kWalls}, 256, false);
  wall_impulse_ = h5::Series(energy, "wall_impulse_Ns", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {kWalls, 3}, 256, false);
  h5::Handle cycles = h5::create_group(file_, "cycles");
  for (const char* name : kCycleNames) cycles_.emplace_back(name, f64(cycles, name));
}

RunFileWriter::RunFileWriter(const std::string& path, bool rotation, const RunFileRows& rows) : rotation_(rotation) {
  file_ = h5::open_file_write(path);
  const hsize_t n = h5::dims(file_, "particles/radius").at(0);
  auto f64 = [&](const std::string& name, std::vector<hsize_t> tail, hsize_t count) {
    return h5::Series::reopen(file_, name, H5T_NATIVE_DOUBLE, std::move(tail), count);
  };
  time_ = f64("time", {}, rows.frames);
  box_z_ = f64("container/z", {}, rows.frames);
  box_vz_ = f64("container/vz", {}, rows.frames);
  auto frames = [&](const std::string& name) {
    return h5::Series::reopen(file_, "particles/" + name, H5T_NATIVE_FLOAT, {n, 3}, rows.frames);
  };
  position_ = frames("position");
  velocity_ = frames("velocity");
  if (rotation_) angular_ = frames("angular_velocity");
  for (const char* name : kEnergyNames) energy_.emplace_back(name, f64(std::string("energy/") + name, {}, rows.energy));
  wall_work_by_wall_ = f64("energy/wall_work_by_wall_J", {kWalls}, rows.energy);
  wall_impulse_ = f64("energy/wall_impulse_Ns", {kWalls, 3}, rows.energy);
  for (const char* name : kCycleNames) cycles_.emplace_back(name, f64(std::string("cycles/") + name, {}, rows.cycles));
}

void RunFileWriter::append_frame(double t, double z, double vz, const std::vector<float>& pos, const std::vector<float>& vel,
                                 const std::vector<float>& ang) {
  time_.append(&t);
  box_z_.append(&z);
  box_vz_.append(&vz);
  position_.append(pos.data());
  velocity_.append(vel.data());
  if (rotation_) angular_.append(ang.data());
  flush();
}

void RunFileWriter::append_energy(const EnergySample& e) {
  const EnergyLedger& L = e.ledger;
  const double values[] = {e.t_s,
                           e.container_z_m,
                           e.container_vz_m_s,
                           e.stored.kinetic_J,
                           e.stored.rotational_J,
                           e.stored.gravitational_J,
                           e.stored.elastic_J,
                           L.wall_work_J,
                           L.normal_damping_J,
                           L.tangential_damping_J,
                           L.sliding_J,
                           L.rolling_J};
  for (std::size_t k = 0; k < energy_.size(); ++k) energy_[k].second.append(&values[k]);
  wall_work_by_wall_.append(L.wall_work_by_wall_J.data());
  double imp[kWalls * 3];
  for (int w = 0; w < kWalls; ++w) {
    imp[3 * w] = L.wall_impulse_Ns[w].x;
    imp[3 * w + 1] = L.wall_impulse_Ns[w].y;
    imp[3 * w + 2] = L.wall_impulse_Ns[w].z;
  }
  wall_impulse_.append(imp);
}

void RunFileWriter::append_cycle(const CycleRecord& c) {
  const double values[] = {static_cast<double>(c.index), c.t_start_s, c.wall_work_J, c.normal_damping_J,
                           c.tangential_damping_J,       c.sliding_J, c.rolling_J,   c.max_overlap_over_d,
                           c.min_floor_force_over_weight, c.host_amplitude_m, c.host_lag_rad};
  for (std::size_t k = 0; k < cycles_.size(); ++k) cycles_[k].second.append(&values[k]);
}

void RunFileWriter::set_record_start(double t_s) { h5::write_double_attribute(file_, "record_start_s", t_s); }

void RunFileWriter::flush() { H5Fflush(file_, H5F_SCOPE_GLOBAL); }

void write_xdmf(const std::string& path, const std::string& h5, const std::vector<double>& times, std::size_t n, bool rotation) {
  std::ofstream x(path);
  x.precision(9);
  const std::size_t frames = times.size();
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
       "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  auto slab = [&](std::size_t f, const char* set) {
    x << "  <DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n << " 3\" Type=\"HyperSlab\">\n"
      << "   <DataItem Dimensions=\"3 3\" Format=\"XML\">" << f << " 0 0 1 1 1 1 " << n << " 3</DataItem>\n"
      << "   <DataItem Dimensions=\"" << frames << " " << n << " 3\" NumberType=\"Float\" Precision=\"4\" "
      << "Format=\"HDF\">" << h5 << ":/particles/" << set << "</DataItem>\n  </DataItem>\n";
  };
  for (std::size_t f = 0; f < frames; ++f) {
    x << " <Grid Name=\"frame" << f << "\" GridType=\"Uniform\">\n  <Time Value=\"" << times[f] << "\"/>\n"
      << "  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
      << "  <Geometry GeometryType=\"XYZ\">\n";
    slab(f, "position");
    x << "  </Geometry>\n  <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
    slab(f, "velocity");
    x << "  </Attribute>\n";
    if (rotation) {
      x << "  <Attribute Name=\"angular_velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
      slab(f, "angular_velocity");
      x << "  </Attribute>\n";
    }
    x << "  <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      << "   <DataItem Dimensions=\"" << n << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
      << ":/particles/radius</DataItem>\n  </Attribute>\n </Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
}

RunFileScene read_run_file_scene(const std::string& path) {
  const h5::Handle f = h5::open_file_read(path);
  RunFileScene s;
  s.file_text = h5::read_string_attribute(f, "scene_file_text");
  s.source = h5::read_string_attribute(f, "scene_source");
  std::istringstream lines(h5::read_string_attribute(f, "scene_overrides"));
  for (std::string o; std::getline(lines, o);) s.overrides.push_back(o);
  return s;
}

}  // namespace rheomap

#include "maps/analysis/fields_file.hpp"

#include "maps/analysis/run_analysis.hpp"
#include "sim/h5.hpp"

namespace rheomap {

FieldsFile FieldsFile::read(const std::filesystem::path& file) {
  h5::Handle f = h5::open_file_read(file.string());
  FieldsFile out;
  constexpr int kMostCells = 1 << 20, kMostBins = 1 << 12;  // along one axis; drive-phase bins: far beyond any grid
  try {
    out.nx = h5::read_count_attribute(f, "nx", 1, kMostCells);
    out.nz = h5::read_count_attribute(f, "nz", 1, kMostCells);
    out.phase_bins = h5::read_count_attribute(f, "phase_bins", 1, kMostBins);
  } catch (const h5::Error& e) {
    throw h5::Error(file.string() + ": " + e.what());
  }
  out.dx_m = h5::read_double_attribute(f, "dx_m");
  out.dz_m = h5::read_double_attribute(f, "dz_m");
  out.depth_m = h5::read_double_attribute(f, "depth_m");
  out.kernel_width_over_d = h5::read_double_attribute(f, "kernel_width_over_d");
  for (const std::string& name : kFieldNames) {
    out.time_averaged[name] = h5::read_doubles(f, "/time_averaged/" + name);
    out.phase_binned[name] = h5::read_doubles(f, "/phase_binned/" + name);
    out.profiles[name] = h5::read_doubles(f, "/profiles/" + name);
  }
  const std::size_t plane = static_cast<std::size_t>(out.nx) * out.nz;
  if (h5::exists(f, "/period_binned/packing_fraction")) {
    out.period_packing_fraction = h5::read_doubles(f, "/period_binned/packing_fraction");
    const std::size_t bins = plane ? out.period_packing_fraction.size() / plane : 0;
    if (out.phase_bins <= 0 || bins == 0 || bins % out.phase_bins || bins * plane != out.period_packing_fraction.size())
      throw h5::Error(file.string() + ": /period_binned/packing_fraction is not whole cycles of the phase bins");
    out.period_cycles = static_cast<int>(bins / out.phase_bins);
  } else {  // written before the period's bins were kept
    out.period_packing_fraction = out.phase_binned.at("packing_fraction");
  }
  return out;
}

void FieldsFile::write(const std::filesystem::path& file, const RunAnalysis& a, const AnalysisOptions& opt) {
  const std::string tmp = file.string() + ".tmp";
  {
    h5::Handle f = h5::create_file(tmp);
    const cg::PlaneCells& c = a.time_averaged.cells;
    for (auto [name, v] : {std::pair{"dx_m", c.dx},
                           {"dz_m", c.dz},
                           {"depth_m", c.depth_m},
                           {"nx", double(c.nx)},
                           {"nz", double(c.nz)},
                           {"phase_bins", double(opt.phase_bins)},
                           {"kernel_width_over_d", opt.kernel_width_over_d}})
      h5::write_double_attribute(f, name, v);
    const hsize_t nz = c.nz, nx = c.nx, nb = a.phase_binned.size();
    h5::Handle avg = h5::create_group(f, "time_averaged");
    h5::Handle bin = h5::create_group(f, "phase_binned");
    h5::Handle prof = h5::create_group(f, "profiles");
    for (const std::string& name : kFieldNames) {
      const auto& field = field_by_name(a.time_averaged, name);
      h5::write_array(avg, name, field, {nz, nx});
      const bool per_mass = name != "packing_fraction" && name != "density";
      h5::write_array(prof, name, cg::profile_over_x(c, field, per_mass ? &a.time_averaged.density_kg_m3 : nullptr), {nz});
      std::vector<double> all;
      for (const auto& b : a.phase_binned) {
        const auto& v = field_by_name(b, name);
        all.insert(all.end(), v.begin(), v.end());
      }
      h5::write_array(bin, name, all, {nb, nz, nx});
    }
    h5::Handle period = h5::create_group(f, "period_binned");
    std::vector<double> phi;
    for (const auto& b : a.period_binned) phi.insert(phi.end(), b.packing_fraction.begin(), b.packing_fraction.end());
    h5::write_array(period, "packing_fraction", phi, {a.period_binned.size(), nz, nx});
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace rheomap

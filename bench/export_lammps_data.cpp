// Writes the settled bed of a scene as a LAMMPS data file (atom_style sphere), so that
// bench/vs_lammps.sh starts both codes from the same particles. Prints rheomap's dt and the
// stiffness scale of the drive (both automatic for the paper scene), for LAMMPS to use the same.
#include <cstdio>
#include <numbers>

#include "sim/fill.hpp"
#include "sim/time_step.hpp"

int main(int argc, char** argv) {
  using namespace rheomap;
  if (argc < 3) {
    std::fprintf(stderr, "usage: export_lammps_data SCENE.toml OUT.data [--set k=v ...]\n");
    return 2;
  }
  std::vector<std::string> sets;
  for (int i = 3; i + 1 < argc; i += 2) sets.push_back(argv[i + 1]);
  const Scene s = load_scene_file(argv[1], sets);
  FillOptions fo;
  fo.cache_dir = default_cache_dir();
  FillInfo info;
  const auto sp = initial_spheres(s, fo, info);
  FILE* f = std::fopen(argv[2], "w");
  std::fprintf(f, "rheomap settled bed\n\n%zu atoms\n1 atom types\n\n", sp.size());
  std::fprintf(f, "0 %.9g xlo xhi\n0 %.9g ylo yhi\n-0.01 %.9g zlo zhi\n\nAtoms # sphere\n\n", s.container.size_m.x,
               s.container.size_m.y, s.container.size_m.z + 0.01);
  const double rho = s.material(s.particles.material).density_kg_m3;
  for (std::size_t k = 0; k < sp.size(); ++k)
    std::fprintf(f, "%zu 1 %.9g %.9g %.12g %.12g %.12g\n", k + 1, sp[k].diameter_m, rho, sp[k].position_m.x, sp[k].position_m.y,
                 sp[k].position_m.z);
  std::fclose(f);
  std::printf("%.9g %.9g\n", choose_time_step(s, drive_impact_speed_m_s(s)).dt_s, s.numerics.stiffness_scale);
  return 0;
}

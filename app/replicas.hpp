#pragma once
// `rheomap run` with run_control.replicas > 1: after the point's own run in DIR, its other beds as
// child runs in DIR/replica_KK (one per core at once; a killed one resumes from its checkpoint), then
// DIR/replicas.json. The replicas run DIR/replica_scene.toml, the point's scene file as its run.h5
// holds it, with the point's overrides.
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace rheomap {

// Exit code: 0; 3 when a replica failed or could not start.
int run_replicas(const Scene& s, const std::string& scene_path, const std::vector<std::string>& overrides, const std::string& out,
                 const std::string& cache_dir, bool quiet);

}  // namespace rheomap

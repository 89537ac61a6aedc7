#pragma once
// What a scene asks of the analysis ([output] analyze, fields), read from its requests.
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace rheomap {

struct AnalysisRequest {
  bool analyze = false;             // analyse when the run ends
  std::vector<std::string> fields;  // fields asked for (all are written)
};

// Throws SceneError naming the key for a field that is not one of kFieldNames.
AnalysisRequest analysis_request(const Scene& s);

}  // namespace rheomap

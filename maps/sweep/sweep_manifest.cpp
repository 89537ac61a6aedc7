#include "maps/sweep/sweep_manifest.hpp"

#include <stdexcept>

#include "maps/analysis/json_file.hpp"

namespace rheomap {
namespace {

nlohmann::json to_json(const SweepManifest& m) {
  nlohmann::json sj;
  sj["base"] = m.base;
  sj["set"] = m.set;
  for (const auto& ax : m.axes) {
    sj["axes"].push_back({{"key", ax.key}, {"values", ax.values}});
    if (!ax.labels.empty()) sj["axes"].back()["labels"] = ax.labels;
  }
  for (const auto& p : m.points) sj["points"].push_back({{"index", p.index}, {"folder", p.folder}, {"values", p.values}});
  if (m.refine)
    sj["refine"] = {{"coarse", {m.refine->coarse_a, m.refine->coarse_b}},
                    {"psi_tolerance", m.refine->psi_tolerance},
                    {"psi_floor", m.refine->psi_floor}};
  if (m.warm_start) sj["warm_start"] = {{"along", m.warm_start->along}, {"direction", m.warm_start->up ? "up" : "down"}};
  return sj;
}

}  // namespace

SweepManifest SweepManifest::of(const SweepSpec& spec) {
  SweepManifest m;
  m.base = spec.base_path;
  m.set = spec.set;
  for (const auto& ax : spec.axes) m.axes.push_back({ax.key, ax.values, ax.labels});
  for (const auto& p : spec.points) m.points.push_back({p.index, p.folder, p.values});
  m.refine = spec.refine;
  m.warm_start = spec.warm_start;
  return m;
}

std::optional<SweepManifest> SweepManifest::read(const std::filesystem::path& dir) {
  if (!std::filesystem::exists(in(dir))) return std::nullopt;
  const auto sj = read_json_file(in(dir));
  if (!sj) throw std::runtime_error(in(dir).string() + ": unreadable (not JSON)");
  try {
    SweepManifest m;
    m.base = sj->value("base", "");
    m.set = sj->value("set", std::vector<std::string>{});
    for (const auto& a : sj->at("axes"))
      m.axes.push_back({a.at("key"), a.at("values").get<std::vector<double>>(), a.value("labels", std::vector<std::string>{})});
    for (const auto& p : sj->at("points"))
      m.points.push_back(
          {p.at("index").get<int>(), p.at("folder").get<std::string>(), p.at("values").get<std::vector<double>>()});
    if (sj->contains("refine")) {
      const auto& r = sj->at("refine");
      RefineSettings rs;
      rs.coarse_a = r.at("coarse").at(0).get<int>();
      rs.coarse_b = r.at("coarse").at(1).get<int>();
      rs.psi_tolerance = r.at("psi_tolerance").get<double>();
      rs.psi_floor = r.at("psi_floor").get<double>();
      m.refine = rs;
    }
    if (sj->contains("warm_start"))
      m.warm_start = SweepWarmStart{sj->at("warm_start").at("along").get<std::string>(),
                                    sj->at("warm_start").at("direction").get<std::string>() == "up"};
    // A manifest written by someone else: every axis with values, every index a number the grid's
    // layout can take (an accuracy study's twin and replicas lie past its grid), every folder a
    // name in this one (never a path out of it), before any reader indexes with them.
    for (const auto& a : m.axes)
      if (a.values.empty()) throw std::runtime_error("axis " + a.key + " has no values");
    for (const auto& p : m.points) {
      if (p.index < 0) throw std::runtime_error("point " + p.folder + ": a negative index");
      if (p.values.size() != m.axes.size()) throw std::runtime_error("point " + p.folder + ": not one value per axis");
      if (p.folder.empty() || p.folder == "." || p.folder == ".." || p.folder.find('/') != std::string::npos)
        throw std::runtime_error("point folder \"" + p.folder + "\" is not a name in the sweep's folder");
    }
    return m;
  } catch (const std::exception& e) {
    throw std::runtime_error(in(dir).string() + ": unreadable: " + e.what());
  }
}

void SweepManifest::write(const std::filesystem::path& dir) const { write_json_atomically(in(dir), to_json(*this)); }

}  // namespace rheomap

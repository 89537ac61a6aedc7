#pragma once
// The accuracy study: one scene run over a ladder of time steps and stiffness scales, each
// setting's results compared with the most accurate one (stiffest, smallest step).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "maps/analysis/phase.hpp"

namespace rheomap {

// The reference's twin runs at this multiple of its step: as accurate to the tolerance's eye,
// another trajectory. How far its psi lies from the reference's is psi's run-to-run spread,
// which a granular bed's chaos sets and no within-run standard error shows.
inline constexpr double kTwinStepFactor = 1.02;

// A setting against the reference: psi (and height, profile, phase) within the tolerance, outside
// it, or unresolved (the bed-to-bed spread of psi at the point exceeds the tolerance: no single run
// can show either), or the run failed.
enum class Verdict { Within, Outside, Unresolved, Failed };
const char* verdict_name(Verdict v);

struct AccuracySetting {
  double stiffness_scale = 0, step_scale = 0;
  std::string folder;  // the point's folder in the study
  bool twin = false;   // the reference's twin, not a setting of the ladder
  // What the run measured.
  double psi = 0, psi_standard_error = 0;  // specific damping capacity and its error over the cycles
  double mean_height_m = 0;                // centre of mass of the time-averaged phi(z) above the floor
  std::vector<double> phi_profile;         // time-averaged phi(z)
  bool profile_kept = false;   // no fields.h5 here: the height and profile errors as accuracy.csv kept them
  std::string kept_reference;  // the folder those kept errors were taken against ("" : none kept)
  Phase phase = Phase::solid;
  double wall_s = 0, dt_s = 0, max_overlap_over_d = 0, residual = 0;
  double cpu_s = -1;    // the run's CPU time (summary.json's process_cpu_s), -1: not recorded
  double steps = 0;     // driven time steps: the setting's cost
  bool ok = false;      // the run finished and was analysed
  std::string failure;  // else why not: the run's own error (an overlap, the ledger) or what is missing
  // Against the reference: relative errors, and the profile's rms difference over its peak.
  double psi_error = 0, height_error = 0, profile_error = 0;
  bool phase_changed = false;
  Verdict verdict = Verdict::Failed;
};

// The study's rule (docs/validation.md): psi agrees when |psi - psi_ref| <= max(tol |psi_ref|,
// psi_floor); the comparison is resolved where psi's bed-to-bed spread is within that tolerance.
// The spread: the standard deviation of psi over the reference's replicas (its replicas.json) where
// there are at least two, else from its twin, |psi_twin - psi_ref| / sqrt 2 (one difference of two
// beds); none (-1): taken as resolved, and said so.
struct AccuracyRule {
  double psi_tolerance = 0;  // absolute
  double bed_spread = -1;    // absolute, -1: not measured
  int spread_beds = 0;       // beds it comes from (2 for the twin)
  bool resolved() const { return bed_spread < 0 || bed_spread <= psi_tolerance; }
};
// Sets every setting's verdict (after compare_to_reference); `replica_beds` and `replica_spread`:
// the reference's beds pooled (replicas.json) and psi's standard deviation over them.
AccuracyRule judge_settings(std::vector<AccuracySetting>& s, int reference, double tol, double psi_floor, int replica_beds = 0,
                            double replica_spread = 0);

// The reference: the largest stiffness scale, and at it the smallest step scale (-1: none ran).
// The twin is never the reference, nor a candidate for the cheapest.
int accuracy_reference(const std::vector<AccuracySetting>& s);
void compare_to_reference(std::vector<AccuracySetting>& s, int reference);
// The cheapest setting judged within, by its driven steps (the reference itself qualifies); -1 when
// none is (none ran, or the point is unresolved). Steps, not seconds: the settings of one point cost
// about the same CPU time a step (docs/validation.md), and a loaded or shared machine's wall time
// ranks them only roughly.
int cheapest_within(const std::vector<AccuracySetting>& s);
// psi's run-to-run spread: the twin's relative distance from the reference (after
// compare_to_reference); -1 when no twin ran.
double run_to_run_spread(const std::vector<AccuracySetting>& s);
// The height of the centroid of phi(z) sampled at z_k = (k + 0.5) dz.
double profile_centroid_m(const std::vector<double>& phi, double dz_m);

// What accuracy.csv keeps of each setting's profile against the reference: a study whose fields.h5
// files are not here (a fresh clone keeps the summaries and the table) is judged and drawn again
// from it, where the setting and the reference are the ones the table was written for.
struct KeptProfile {
  double stiffness_scale = 0, step_scale = 0, mean_height_m = 0, height_error = 0, profile_error = 0;
};
struct KeptProfiles {
  std::map<std::string, KeptProfile> by_folder;  // the settings that ran
  std::string reference;                         // the reference's folder ("" : the table does not say)
};
// The failure of a setting whose profile is neither here nor kept: the study cannot be judged here.
inline constexpr const char* kNoProfile = "no fields.h5, and accuracy.csv keeps no profile of this setting";

// One setting's measurements from its run folder (summary.json and fields.h5, else its row of
// `kept`): ok false, with the failure, when the run failed or was not analysed.
AccuracySetting read_accuracy_setting(const std::filesystem::path& dir, double stiffness_scale, double step_scale,
                                      const KeptProfiles& kept = {});

// accuracy.csv: a row per setting, `reference` its index; written aside and renamed.
void write_accuracy_csv(const std::filesystem::path& file, const std::vector<AccuracySetting>& s, int reference);
// Its profile columns (by the header's names: older tables have fewer columns); a row with a cell
// that is not a finite number, or of a failed setting, keeps nothing; empty where there is no table.
KeptProfiles read_kept_profiles(const std::filesystem::path& file);

}  // namespace rheomap

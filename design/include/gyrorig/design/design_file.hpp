#pragma once
// The design file of `gyrorig design` (docs/design.md):
//
//   design: {name: paper_pot, description: ...}   # name required, a plain file name
//   base: ../paper_idg300.yaml                     # the scene, relative to this file
//   seed: 1                                        # NLopt's and the recordings' (default: the
//                                                  # base scene's seed)
//   reference: pot                                 # or encoder: the Kc judged (default pot)
//   set:                                           # optional: keys every design and the base
//     calibrate.bootstrap_replicates: 200          # take (a sweep's one-value grid)
//   variables:                                     # scene keys or calibrate.<option>, as a
//     trial.release_deg: {min: -60, max: -20, step: 1}        # sweep's keys (sweep_file.hpp)
//     sensors.pot_static.trials: {min: 3, max: 20, integer: true}
//     calibrate.zero_rate_scale: {choices: [false, true]}
//   constraints:                                   # on what the model computes, min and/or max
//     peak_rate_fraction: {max: 0.9}
//     swing_s: {max: 120}
//   objective:
//     minimize: expected_rms_error_pct             # or combined_uncertainty_pct
//     time_on_rig_weight_pct_per_s: 0.0001         # optional: + this x time_on_rig_s
//   # or two of the quantities the model computes, for their Pareto front (pareto.hpp):
//   #   objective: {minimize: [expected_rms_error_pct, time_on_rig_s], front_points: 5}
//   search:
//     global: {algorithm: GN_DIRECT_L, evaluations: 40}   # an NLopt GN_ algorithm
//     local: {algorithm: LN_BOBYQA, evaluations: 20}      # then an NLopt LN_ one
//   confirm: {top: 3, seeds: 100}                  # Monte Carlo on common seeds
//
// Everything is checked before anything runs: each variable at its bounds (and each choice)
// applied to the base scene or the calibration options, as a sweep's keys are; a bad file is a
// core::InputError "FILE:LINE: key: message".
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gyrorig::design {

enum class VariableKind { kContinuous, kStepped, kChoice };

struct Variable {
  std::string key;  // a scene path as --set takes it, or calibrate.<option>
  int line = 0;
  VariableKind kind = VariableKind::kContinuous;
  // The search's coordinate: continuous and stepped in [min, max] (the key's own units); a
  // choice's index in [0, choices - 1].
  double min = 0.0, max = 0.0;
  double step = 0.0;  // kStepped: values min + i step (an integer variable has step 1)
  std::vector<std::string> choices;
  bool is_calibration() const;
  // x moved onto the variable's values: clamped, a step's nearest, a choice's nearest index.
  double snap(double x) const;
  // The --set text of a snapped x.
  std::string text_of(double x) const;
};

// What the model computes for a design (model.hpp), by the name a file gives it.
enum class Quantity {
  kCombinedUncertaintyPct,  // the budget's u_c of the least-squares Kc, % of Kc
  kExpectedRmsErrorPct,     // sqrt(u_c^2 + bias^2): the line's bend is a bias
  kPeakRateFraction,        // the truth's peak rate / the gyro's full scale
  kSwingS,                  // release to the swing's stop
  kTimeOnRigS,              // the static holds, the rest before release and the swing
  kArmMassKg,               // the swinging arm with all it carries
  // How far the pot's swing reaches beyond the static table's angles (0 inside, or with no
  // table): there the pot's fit is extrapolated, a bias no budget line carries.
  kSwingBeyondTableDeg,
};
inline constexpr std::size_t kQuantities = 7;
const std::vector<std::string>& quantity_names();  // in Quantity's order
std::string to_string(Quantity q);

struct Constraint {
  Quantity quantity = Quantity::kSwingS;
  int line = 0;
  std::optional<double> min, max;
};

struct ObjectiveSpec {
  Quantity quantity = Quantity::kExpectedRmsErrorPct;
  int line = 0;
  double time_weight_pct_per_s = 0.0;  // objective += this x time_on_rig_s
  // Present: the front of `quantity` against this one (any two different quantities; no
  // time weight), scanned at front_points bounds on it (pareto.hpp).
  std::optional<Quantity> second;
  std::size_t front_points = 5;
};

struct Algorithm {
  std::string name;  // NLopt's, e.g. GN_DIRECT_L
  int evaluations = 0;
  int line = 0;
};

struct FixedKey {
  std::string key;
  int line = 0;
  std::string value;  // as --set takes it
};

struct DesignSpec {
  std::string file, name, description;
  std::string base;  // resolved against the design file's folder
  std::uint64_t seed = 1;
  std::string channel;  // the base scene's first calibrated gyro
  // reference: encoder: Kc is the one against the base scene's encoder (its budget, its Monte
  // Carlo errors); default the pot's.
  bool encoder_reference = false;
  std::vector<FixedKey> fixed;  // set:
  std::vector<Variable> variables;
  std::vector<Constraint> constraints;
  ObjectiveSpec objective;
  Algorithm global, local;
  std::size_t top = 3, seeds = 20;
};

// Reads and checks a design file. Throws core::InputError naming the file, line and key.
DesignSpec read_design_file(const std::string& path);
// The same for a design held as text: `name` stands for the file in messages, and a relative
// base scene is taken under `folder`.
DesignSpec read_design_text(const std::string& text, const std::string& name,
                            const std::filesystem::path& folder);

}  // namespace gyrorig::design

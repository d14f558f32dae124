#pragma once
// An experiment file turned into an indexed list of trials (experiments/trial_source.h).
//
// Trial t: group g = t / trials_per_group picks the grid point; the trial's seed is
// engine::trial_seed(master seed, t) (with experiment.paired_axes: that of the same trial in
// the group at the paired axes' first values, so paired groups draw alike); its random draws use Rng(splitmix64(seed ^ kDrawStream))
// and its sensor noise Rng(seed), so adding a random parameter does not change the noise.
// Values are resolved in this order, later winning: object card < fixed file values and
// --set < grid point < random draws.

#include "engine/hand_scene.h"
#include "experiments/experiment_file.h"
#include "experiments/hand_trial.h"
#include "experiments/hold_checks.h"
#include "experiments/key_info.h"
#include "experiments/pinch_trial.h"
#include "experiments/trial_fields.h"
#include "experiments/trial_keys.h"
#include "experiments/trial_source.h"
#include "policies/grasp_synergy.h"
#include "policies/param_fields.h"

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace griplab::experiments {

/// The column of a trial's drawn value for a key that is also swept: "object.mass_kg (drawn)"
/// (the key's own column holds the grid point).
inline constexpr const char* kDrawnSuffix = " (drawn)";

/// Everything needed to run one trial, typed.
struct ResolvedTrial {
  TrialInputs inputs;
  std::string object_name;
  std::string policy_name;
  policies::ParamValues policy_params;
  std::string controller_name;
  policies::ParamValues controller_params;
  std::vector<ParameterValue> parameters;  ///< the swept and random values of this trial
  /// An articulated hand's card file (hand.card of kind "urdf"); empty for the pinch gripper.
  std::filesystem::path hand_card_file;
  /// That hand, loaded once per run; null for the pinch gripper.
  std::shared_ptr<const engine::HandModel> hand_model;
  /// Articulated hands: the other objects on the table (scene.other_objects) and their placement.
  std::vector<engine::ObjectSpec> other_objects;
  double placement_margin_m = 0.01;
  double keep_out_radius_m = 0.12;
  std::vector<double> palm_pose;
  engine::GraspCentre grasp_centre = engine::GraspCentre::centre_of_mass;
  /// Articulated hands: grasp.synergy, and its postures when the policy commands a grasp size
  /// (prepared once per run, like hand_model).
  std::string grasp_synergy;
  std::shared_ptr<const policies::GraspSynergy> synergy;
  std::uint64_t group = 0;
};

/// The inputs of an articulated-hand trial from its resolved settings.
[[nodiscard]] HandTrialInputs hand_trial_inputs(const ResolvedTrial& r);

class Experiment final : public TrialSource {
 public:
  /// Checks every group's resolved settings (no world is built). Throws InputError.
  explicit Experiment(ExperimentFile file);

  [[nodiscard]] std::string name() const override { return file_.name; }
  [[nodiscard]] std::uint64_t trial_count() const override { return file_.trial_count(); }
  [[nodiscard]] std::uint64_t master_seed() const override { return file_.seed; }
  [[nodiscard]] std::vector<std::string> parameter_keys() const override { return parameter_keys_; }
  [[nodiscard]] std::vector<std::string> swept_keys() const override { return swept_keys_; }
  /// The hold checks (hold_checks.h) when any trial runs an articulated hand, then the
  /// place and handover measures (release_watch.h) when any trial places or hands over.
  [[nodiscard]] std::vector<std::string> measure_keys() const override { return measure_keys_; }
  [[nodiscard]] TrialRow run(std::uint64_t trial) const override;

  /// Runs one trial and streams its time series to `trace`.
  [[nodiscard]] TrialRow run_traced(std::uint64_t trial, const TraceSink& trace) const;
  /// The same for an articulated hand's trial (the other kind of trial ignores its sink).
  [[nodiscard]] TrialRow run_traced(std::uint64_t trial, const TraceSink& trace,
                                    const HandTraceSink& hand_trace) const;
  [[nodiscard]] ResolvedTrial resolve(std::uint64_t trial) const;
  [[nodiscard]] const ExperimentFile& file() const { return file_; }
  /// Every distinct mesh object of the experiment, checked when it was constructed, with a
  /// line describing it ("mesh muffin.obj x 1: 1 972 triangles, ...").
  [[nodiscard]] const std::vector<std::string>& mesh_lines() const { return mesh_lines_; }

 private:
  /// A random draw forced to one end of its support (for check_draw_supports).
  struct DrawEnd {
    const RandomDraw* draw = nullptr;
    bool high = false;
  };
  [[nodiscard]] ResolvedTrial resolve_at(std::uint64_t trial, const DrawEnd& end) const;
  /// The trial index whose seed trial `trial` takes: itself, or with experiment.paired_axes
  /// the same trial of the group at the paired axes' first values.
  [[nodiscard]] std::uint64_t seed_index(std::uint64_t trial) const;
  /// Every bounded draw at both ends of its support resolves to valid settings, in every
  /// group. Throws InputError.
  void check_draw_supports() const;
  /// Loads, validates and decomposes the trial's mesh object, once per distinct mesh.
  /// Throws InputError.
  void prepare_mesh_of(const ResolvedTrial& r);
  void prepare_mesh(const engine::ObjectSpec& o, double contact_margin_m);
  /// The articulated-hand scene keys of a trial (other objects, placement, palm pose) into `r`;
  /// InputError for the ones the pinch gripper does not take.
  void resolve_hand_scene(const FlatConfig& cfg, const TrialSettings& t, ResolvedTrial& r) const;
  /// The object cards named by scene.other_objects (`value`), each read as object.card is.
  [[nodiscard]] std::vector<engine::ObjectSpec> resolve_other_objects(const ConfigValue& value) const;
  /// Applies hand.card: a parallel jaw's card fills the hand.* keys left open; an articulated
  /// hand's card is named in `r` (with its model, once prepare_hand_of has loaded it).
  void apply_hand_card(FlatConfig& cfg, ResolvedTrial& r) const;
  /// Loads the trial's articulated hand card and robot, once per distinct card. Throws
  /// InputError.
  void prepare_hand_of(const ResolvedTrial& r);
  /// Solves the trial's grasp synergy once per hand card and type, when its policy uses one
  /// (engine/robot/grasp_synergy_ik.h). Throws InputError for a type the card lacks.
  void prepare_synergy_of(const ResolvedTrial& r);
  /// The prepared synergy of `r`'s hand and type, or null.
  [[nodiscard]] std::shared_ptr<const policies::GraspSynergy> synergy_of(const ResolvedTrial& r) const;

  ExperimentFile file_;
  std::vector<std::string> mesh_lines_;
  /// Each distinct mesh, loaded and decomposed once (engine/prepared_mesh.h), by key; filled
  /// by the constructor, read-only after it, so trials on any thread share it.
  std::map<std::string, std::shared_ptr<const engine::PreparedMesh>> prepared_;
  /// Each distinct articulated hand card, loaded once, by card file; like prepared_.
  std::map<std::filesystem::path, std::shared_ptr<const engine::HandModel>> hands_;
  /// Each grasp synergy a run uses, by hand card file and type; like prepared_.
  std::map<std::pair<std::filesystem::path, std::string>, std::shared_ptr<const policies::GraspSynergy>> synergies_;
  std::vector<std::string> parameter_keys_;
  std::vector<std::string> measure_keys_;
  std::vector<std::string> swept_keys_;
  bool with_place_ = false;     ///< some group places (protocol.place_s > 0)
  bool with_handover_ = false;  ///< some group hands over (protocol.receiver_weights > 0)
};

}  // namespace griplab::experiments

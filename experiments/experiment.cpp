#include "experiments/experiment.h"

#include "engine/field_check.h"
#include "engine/input_error.h"
#include "engine/object_check.h"
#include "engine/prepared_mesh.h"
#include "engine/random.h"
#include "engine/robot/grasp_synergy_ik.h"
#include "experiments/hand_card.h"
#include "experiments/hand_policy_keys.h"
#include "experiments/hold_checks.h"
#include "experiments/number_format.h"
#include "experiments/release_watch.h"
#include "experiments/trial_keys.h"
#include "policies/policy_registry.h"
#include "policies/tactile_synergy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

namespace griplab::experiments {
namespace {

constexpr std::uint64_t kDrawStream = 0x5EED0F0B1EC75ULL;
/// The stream of a trial's scene placement (the other objects' yaws and places).
constexpr std::uint64_t kPlacementStream = 0x91ACE5CE7EULL;

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1u : 0u)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

/// Throws for a key nobody reads, naming the close matches.
[[noreturn]] void unknown_key(const std::string& key, const ConfigValue& v,
                              const std::vector<std::string>& known) {
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const std::string& k : known) ranked.emplace_back(edit_distance(key, k), k);
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> close;
  for (std::size_t i = 0; i < ranked.size() && close.size() < 3; ++i) {
    if (ranked[i].first <= std::max<std::size_t>(3, key.size() / 3)) close.push_back(ranked[i].second);
  }
  throw InputError(v.origin + ": unknown key '" + key + "'" +
                   (close.empty() ? std::string(" (see `griplab list keys`)")
                                  : "; did you mean " + join(close, ", ") + "?"));
}

std::filesystem::path card_path(const std::string& name) {
  return griplab_home() / "assets" / "objects" / (name + ".toml");
}

/// Object card `name` as object.* keys, with object.name = `name`; `named_by` (origin and key
/// of the reference) for the error when there is no such card.
FlatConfig load_object_card(const std::string& name, const std::string& named_by) {
  const std::filesystem::path path = card_path(name);
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(named_by + " = \"" + name + "\": no card " + path.string() +
                     " (see `griplab list objects`)");
  }
  FlatConfig card = load_flat_toml(path, "object.");
  card.emplace("object.name", ConfigValue{name, path.string()});
  return card;
}

/// Whether object.mesh makes the object a mesh (README, "Decisions"): it does unless
/// object.shape comes from a stronger source (--set over the file and the grid, those over
/// the object card), so `--set object.shape=box` on a mesh card makes a box and
/// `--set object.mesh=...` on a box file a mesh.
bool mesh_decides_shape(const FlatConfig& cfg, const std::set<std::string>& from_card) {
  const auto mesh = cfg.find("object.mesh");
  if (mesh == cfg.end()) return false;
  const auto shape = cfg.find("object.shape");
  if (shape == cfg.end()) return true;
  const auto level = [&](const std::string& key, const ConfigValue& v) {
    return from_card.count(key) ? 0 : v.origin.starts_with("--set") ? 2 : 1;
  };
  return level("object.mesh", mesh->second) >= level("object.shape", shape->second);
}

double draw(const RandomDraw& d, const FlatConfig& cfg, engine::Rng& rng, ConfigValue& out) {
  out.origin = d.origin;
  switch (d.kind) {
    case DistributionKind::relative: {
      const auto it = cfg.find(d.key);
      if (it == cfg.end() || !it->second.is_number()) {
        throw InputError(d.origin + ": " + d.key +
                         ": a relative draw needs a nominal number (from the card or file)");
      }
      const double nominal = std::get<double>(it->second.value);
      return std::clamp(nominal * rng.uniform(1.0 - d.a, 1.0 + d.a), d.min, d.max);
    }
    case DistributionKind::uniform: return rng.uniform(d.a, d.b);
    case DistributionKind::log_uniform:
      return std::exp(rng.uniform(std::log(d.a), std::log(d.b)));
    case DistributionKind::normal: return std::clamp(rng.normal(d.a, d.b), d.min, d.max);
    case DistributionKind::choice: break;
  }
  const auto i = static_cast<std::size_t>(rng.uniform01() * static_cast<double>(d.choices.size()));
  out = d.choices[std::min(i, d.choices.size() - 1)];
  return 0.0;
}

/// The lowest or highest value draw `d` can take (relative, uniform, log_uniform, or a
/// bounded normal).
double support_end(const RandomDraw& d, const FlatConfig& cfg, bool high) {
  switch (d.kind) {
    case DistributionKind::relative: {
      const double nominal = std::get<double>(cfg.at(d.key).value);  // draw() checked it
      return std::clamp(nominal * (high ? 1.0 + d.a : 1.0 - d.a), d.min, d.max);
    }
    case DistributionKind::uniform:
    case DistributionKind::log_uniform: return high ? d.b : d.a;
    case DistributionKind::normal: return high ? d.max : d.min;
    case DistributionKind::choice: break;
  }
  return 0.0;
}

/// A policy or force-controller parameter's value; they are all numbers.
double number_of(const std::string& key, const ConfigValue& v) {
  if (!v.is_number()) throw InputError(v.origin + ": " + key + " = " + v.to_text() + ": expected a number");
  return std::get<double>(v.value);
}

ParameterValue parameter_of(const std::string& key, const ConfigValue& v) {
  ParameterValue p;
  p.key = key;
  if (v.is_number()) {
    p.number = std::get<double>(v.value);
  } else {
    p.is_text = true;
    p.text = v.is_text() ? std::get<std::string>(v.value) : v.to_text();
  }
  return p;
}

/// Every bad articulated-hand scene key of `t` (placement and palm pose).
std::vector<std::string> hand_scene_problems(const TrialSettings& t) {
  engine::FieldCheck c("scene");
  c.non_negative("placement_margin_m", t.placement_margin_m);
  c.non_negative("keep_out_radius_m", t.keep_out_radius_m);
  std::vector<std::string> problems = std::move(c).problems();
  if (std::string why = engine::palm_pose_problem(t.palm_pose); !why.empty()) problems.push_back(why);
  if (t.grasp_source == engine::GraspSource::card && t.palm_pose.empty()) {
    problems.emplace_back("grasp.source = \"card\" needs scene.palm_pose (6 numbers)");
  }
  if (t.grasp_source != engine::GraspSource::card && !t.palm_pose.empty()) {
    problems.emplace_back("scene.palm_pose is used only with grasp.source = \"card\"");
  }
  for (std::string& p : t.prediction.search.validate()) problems.push_back(std::move(p));
  for (std::string& p : t.prediction.camera.validate()) problems.push_back(std::move(p));
  return problems;
}

}  // namespace

Experiment::Experiment(ExperimentFile file) : file_(std::move(file)) {
  if (file_.trial_count() == 0) throw InputError(file_.path.string() + ": the experiment has no trials");
  for (const SweepAxis& a : file_.sweep) {
    swept_keys_.push_back(a.key);
    parameter_keys_.push_back(a.key);
  }
  // A draw on a swept key varies each trial around its grid point: the group (and its label
  // in the reports) is the grid point, the trial's drawn value its own column.
  for (const RandomDraw& d : file_.random) {
    const bool swept = std::find(swept_keys_.begin(), swept_keys_.end(), d.key) != swept_keys_.end();
    const std::string column = swept ? d.key + kDrawnSuffix : d.key;
    if (std::find(parameter_keys_.begin(), parameter_keys_.end(), column) == parameter_keys_.end()) {
      parameter_keys_.push_back(column);
    }
  }
  // Resolve the first trial of every group: every key, type and range is checked up front.
  bool with_hand = false;
  bool with_others = false;
  for (std::uint64_t g = 0; g < file_.group_count(); ++g) {
    const ResolvedTrial r = resolve(g * file_.trials_per_group);
    prepare_mesh_of(r);
    prepare_hand_of(r);
    prepare_synergy_of(r);
    with_hand = with_hand || !r.hand_card_file.empty();
    with_others = with_others || !r.other_objects.empty();
    with_place_ = with_place_ || r.inputs.protocol.places();
    with_handover_ = with_handover_ || r.inputs.protocol.receiver.active();
  }
  for (const RandomDraw& d : file_.random) with_hand = with_hand || d.key == "hand.card";
  if (with_hand) {
    measure_keys_ = kHoldCheckKeys;
    measure_keys_.push_back(kGraspRotationKey);
  }
  if (with_others) measure_keys_.push_back(kOthersMovedKey);
  if (with_place_) measure_keys_.insert(measure_keys_.end(), kPlaceMeasureKeys.begin(), kPlaceMeasureKeys.end());
  if (with_handover_) {
    measure_keys_.insert(measure_keys_.end(), kHandoverMeasureKeys.begin(), kHandoverMeasureKeys.end());
  }
  if (file_.report_table == PaperTable::league) measure_keys_.emplace_back(kGraspTimeKey);
  check_draw_supports();
}

void Experiment::check_draw_supports() const {
  for (const RandomDraw& d : file_.random) {
    const bool bounded = d.kind == DistributionKind::relative || d.kind == DistributionKind::uniform ||
                         d.kind == DistributionKind::log_uniform ||
                         (d.kind == DistributionKind::normal && d.min > -1e300 && d.max < 1e300);
    if (!bounded) continue;
    for (std::uint64_t g = 0; g < file_.group_count(); ++g) {
      for (const bool high : {false, true}) {
        try {
          (void)resolve_at(g * file_.trials_per_group, {&d, high});
        } catch (const InputError& e) {
          throw InputError(d.origin + ": [random] " + d.key + ": the draw's " +
                           (high ? "highest" : "lowest") + " value is out of range: " + e.what());
        }
      }
    }
  }
}

void Experiment::prepare_mesh_of(const ResolvedTrial& r) {
  prepare_mesh(r.inputs.scene.object, r.inputs.scene.world.contact_margin_m);
  for (const engine::ObjectSpec& o : r.other_objects) prepare_mesh(o, r.inputs.scene.world.contact_margin_m);
}

void Experiment::prepare_mesh(const engine::ObjectSpec& o, double contact_margin_m) {
  if (o.shape != engine::ShapeKind::mesh) return;
  const std::string key = engine::prepared_mesh_key(o);
  if (prepared_.count(key)) return;
  engine::ObjectSummary s;
  try {
    engine::ObjectSpec with_mesh = o;
    with_mesh.prepared_mesh = engine::prepare_mesh(o);
    s = engine::check_object(with_mesh, contact_margin_m);
    prepared_.emplace(key, with_mesh.prepared_mesh);
  } catch (const InputError& e) {
    throw InputError(file_.path.string() + ": object.mesh = \"" + o.mesh_file.string() +
                     "\": " + e.what());
  }
  std::ostringstream line;
  line << "mesh " << o.mesh_file.filename().string() << " x " << format_number(o.mesh_scale_to_m)
       << ": " << s.triangles << " triangles, " << std::fixed << std::setprecision(1)
       << 1e3 * s.extent_m.x() << " x " << 1e3 * s.extent_m.y() << " x " << 1e3 * s.extent_m.z()
       << " mm, " << 1e6 * s.volume_m3 << " cm^3, " << s.collision_parts
       << (s.collision_parts == 1 ? " hull" : " hulls");
  mesh_lines_.push_back(line.str());
}

void Experiment::resolve_hand_scene(const FlatConfig& cfg, const TrialSettings& t, ResolvedTrial& r) const {
  const bool pinch = r.hand_card_file.empty();
  if (const auto others = cfg.find("scene.other_objects"); others != cfg.end() && !t.other_objects.empty()) {
    if (pinch) {
      throw InputError(others->second.origin + ": scene.other_objects: several objects on the table "
                       "need an articulated hand (hand.card = leap_hand)");
    }
    r.other_objects = resolve_other_objects(others->second);
  }
  if (!t.palm_pose.empty() && pinch) {
    throw InputError(cfg.at("scene.palm_pose").origin + ": scene.palm_pose: the pinch gripper's pose "
                     "comes from scene.grasp_height_m; the palm pose is for articulated hands");
  }
  if (t.grasp_centre != engine::GraspCentre::centre_of_mass && pinch) {
    throw InputError(cfg.at("scene.grasp_centre").origin + ": scene.grasp_centre: the pinch gripper "
                     "grasps over the centre of mass; the choice is for articulated hands");
  }
  if (t.grasp_source == engine::GraspSource::card && pinch) {
    throw InputError(cfg.at("grasp.source").origin + ": grasp.source = \"card\": the pinch gripper has no palm "
                     "pose to give; its grasp comes from its bounds, a prediction or the oracle");
  }
  if (t.protocol.push.active() && pinch) {
    const auto push = cfg.find("protocol.push_N");
    throw InputError((push != cfg.end() ? push->second.origin + ": " : std::string()) +
                     "protocol.push_N: the push is implemented for articulated hands (hand.card = leap_hand)");
  }
  if ((t.protocol.places() || t.protocol.receiver.active()) && pinch) {
    const char* key = t.protocol.places() ? "protocol.place_s" : "protocol.receiver_weights";
    const auto it = cfg.find(key);
    throw InputError((it != cfg.end() ? it->second.origin + ": " : std::string()) + key +
                     ": placing and handing over are implemented for articulated hands (hand.card = leap_hand)");
  }
  r.placement_margin_m = t.placement_margin_m;
  r.keep_out_radius_m = t.keep_out_radius_m;
  r.palm_pose = t.palm_pose;
  r.grasp_centre = t.grasp_centre;
  r.grasp_synergy = t.grasp_synergy;
  r.inputs.grasp_source = t.grasp_source;
  r.inputs.prediction = t.prediction;
}

std::vector<engine::ObjectSpec> Experiment::resolve_other_objects(const ConfigValue& value) const {
  std::vector<engine::ObjectSpec> out;
  std::stringstream names(std::get<std::string>(value.value));
  for (std::string name; std::getline(names, name, ',');) {
    name.erase(0, name.find_first_not_of(' '));
    name.erase(name.find_last_not_of(' ') + 1);
    if (name.empty()) continue;
    const FlatConfig card = load_object_card(name, value.origin + ": scene.other_objects");
    TrialSettings settings;
    (void)read_trial_settings(card, settings);
    if (card.count("object.mesh")) settings.scene.object.shape = engine::ShapeKind::mesh;
    out.push_back(settings.scene.object);
  }
  return out;
}

void Experiment::prepare_hand_of(const ResolvedTrial& r) {
  if (r.hand_card_file.empty() || hands_.count(r.hand_card_file)) return;
  LoadedHand loaded = load_hand_card(r.hand_card_file);
  auto model = std::make_shared<engine::HandModel>();
  model->card = std::move(loaded.card);
  model->robot = std::move(loaded.robot);
  std::ostringstream line;
  line << "hand " << model->card.name << ": " << model->robot.joints.size() << " joints, "
       << model->card.fingers.size() << " fingertip sensors, " << std::fixed
       << std::setprecision(3) << model->robot.total_mass_kg() << " kg";
  mesh_lines_.push_back(line.str());
  hands_.emplace(r.hand_card_file, std::move(model));
}

namespace {

bool uses_synergy(const ResolvedTrial& r) {
  return !r.hand_card_file.empty() && r.policy_name == policies::TactileSynergy::kName;
}

}  // namespace

void Experiment::prepare_synergy_of(const ResolvedTrial& r) {
  if (!uses_synergy(r)) return;
  const auto key = std::pair{r.hand_card_file, r.grasp_synergy};
  if (synergies_.count(key)) return;
  const engine::HandModel& model = *hands_.at(r.hand_card_file);
  const engine::SynergySpec* spec = model.card.synergy(r.grasp_synergy);
  if (!spec) {
    std::string names;
    for (const engine::SynergySpec& s : model.card.synergies) names += (names.empty() ? "" : ", ") + s.name;
    throw InputError(file_.path.string() + ": grasp.synergy = \"" + r.grasp_synergy + "\": " +
                     r.hand_card_file.string() + " has no such [[hand.synergies]]" +
                     (names.empty() ? std::string(" (it has none)") : "; it has " + names));
  }
  try {
    const engine::SynergyPostures table = engine::solve_grasp_synergy(model.card, model.robot, *spec);
    std::vector<policies::SynergySample> samples;
    for (std::size_t i = 0; i < table.sizes_m.size(); ++i) samples.push_back({table.sizes_m[i], table.postures[i]});
    synergies_.emplace(key, std::make_shared<const policies::GraspSynergy>(spec->name, std::move(samples), table.fingers));
  } catch (const std::invalid_argument& e) {
    throw InputError(file_.path.string() + ": grasp.synergy = \"" + r.grasp_synergy + "\": " + e.what());
  }
}

std::shared_ptr<const policies::GraspSynergy> Experiment::synergy_of(const ResolvedTrial& r) const {
  if (!uses_synergy(r)) return nullptr;
  const auto it = synergies_.find(std::pair{r.hand_card_file, r.grasp_synergy});
  return it == synergies_.end() ? nullptr : it->second;
}

void Experiment::apply_hand_card(FlatConfig& cfg, ResolvedTrial& r) const {
  const auto it = cfg.find("hand.card");
  if (it == cfg.end() || !it->second.is_text()) return;
  const std::string card = std::get<std::string>(it->second.value);
  const std::filesystem::path path = hand_card_path(card);
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(it->second.origin + ": hand.card = \"" + card + "\": no card " +
                     path.string() + " (see `griplab list hands`)");
  }
  if (const auto h = hands_.find(path); h != hands_.end()) {
    r.hand_card_file = path;
    r.hand_model = h->second;
  } else if (hand_card_kind(path) == "urdf") {
    r.hand_card_file = path;  // loaded by prepare_hand_of
  } else {
    for (auto& [k, v] : load_flat_toml(path, "")) {
      if (k != "hand.kind" && k != "hand.name") cfg.emplace(k, v);
    }
  }
}

ResolvedTrial Experiment::resolve(std::uint64_t trial) const { return resolve_at(trial, {}); }

std::uint64_t Experiment::seed_index(std::uint64_t trial) const {
  if (file_.paired_axes.empty()) return trial;
  // The group's grid coordinates, the paired axes' set to their first value.
  std::uint64_t rest = trial / file_.trials_per_group;
  std::uint64_t group = 0;
  std::uint64_t stride = 1;
  for (std::size_t i = file_.sweep.size(); i-- > 0;) {
    const SweepAxis& axis = file_.sweep[i];
    const std::uint64_t n = axis.values.size();
    const bool paired = std::find(file_.paired_axes.begin(), file_.paired_axes.end(), axis.key) != file_.paired_axes.end();
    group += (paired ? 0 : rest % n) * stride;
    stride *= n;
    rest /= n;
  }
  return group * file_.trials_per_group + trial % file_.trials_per_group;
}

ResolvedTrial Experiment::resolve_at(std::uint64_t trial, const DrawEnd& end) const {
  ResolvedTrial r;
  r.group = trial / file_.trials_per_group;
  const std::uint64_t seed = engine::trial_seed(file_.seed, seed_index(trial));
  r.inputs.seed = seed;

  FlatConfig cfg = file_.fixed;
  std::uint64_t rest = r.group;
  for (std::size_t i = file_.sweep.size(); i-- > 0;) {
    const SweepAxis& axis = file_.sweep[i];
    const std::size_t at = rest % axis.values.size();
    cfg[axis.key] = axis.values[at];
    for (const auto& [key, value] : axis.linked[at]) cfg[key] = value;
    rest /= axis.values.size();
  }
  // The object card fills what the file, the grid and --set left open.
  std::set<std::string> from_card;
  if (const auto it = cfg.find("object.card"); it != cfg.end() && it->second.is_text()) {
    const std::string card = std::get<std::string>(it->second.value);
    for (auto& [k, v] : load_object_card(card, it->second.origin + ": object.card")) {
      if (cfg.emplace(k, v).second) from_card.insert(k);
    }
  }
  apply_hand_card(cfg, r);
  // A mesh object is named after its file, unless a name comes with it: from the same file
  // or card, or from --set when the mesh came from --set too.
  if (const auto mesh = cfg.find("object.mesh"); mesh != cfg.end() && mesh->second.is_text()) {
    const auto name = cfg.find("object.name");
    const bool mesh_set = mesh->second.origin.starts_with("--set");
    const bool name_set = name != cfg.end() && name->second.origin.starts_with("--set");
    if (name == cfg.end() || (mesh_set && !name_set)) {
      const std::string stem =
          std::filesystem::path(std::get<std::string>(mesh->second.value)).stem().string();
      cfg["object.name"] = ConfigValue{stem, mesh->second.origin};
    }
  }
  const FlatConfig grid = cfg;  // the group's values, before this trial's draws
  engine::Rng draws(engine::splitmix64(seed ^ kDrawStream));
  for (const RandomDraw& d : file_.random) {
    ConfigValue v;
    double x = draw(d, cfg, draws, v);
    if (&d == end.draw) x = support_end(d, cfg, end.high);
    if (d.kind != DistributionKind::choice) v.value = x;
    cfg[d.key] = v;
  }

  const bool articulated = !r.hand_card_file.empty();
  const std::string hand_policy = articulated ? hand_policy_name(cfg) : std::string();
  if (articulated) refuse_grip_keys(cfg, hand_policy);
  TrialSettings t;
  const std::set<std::string> used = read_trial_settings(cfg, t);
  if (articulated) t.policy = hand_policy;
  std::vector<std::string> known;
  for (const KeyInfo& k : list_trial_keys()) known.push_back(k.key);
  for (const auto& [key, value] : cfg) {
    if (used.count(key)) continue;
    if (key.starts_with("policy.")) {
      // "policy.NAME.param" applies only when policy NAME runs (experiments comparing
      // policies); "policy.param" applies to whichever policy runs.
      std::string param = key.substr(7);
      if (const auto dot = param.find('.'); dot != std::string::npos) {
        const std::string owner = param.substr(0, dot);
        if (owner != t.policy) {
          if (!is_known_policy(owner)) unknown_key(key, value, known);
          continue;
        }
        param = param.substr(dot + 1);
      }
      r.policy_params[param] = number_of(key, value);
    } else if (key.starts_with("force_controller.")) {
      r.controller_params[key.substr(17)] = number_of(key, value);
    } else {
      unknown_key(key, value, known);
    }
  }
  if (mesh_decides_shape(cfg, from_card)) t.scene.object.shape = engine::ShapeKind::mesh;
  if (t.grip.initial_N >= 0.0) {
    r.policy_params[t.policy == "open_loop" ? "grip_N" : "initial_grip_N"] = t.grip.initial_N;
  }
  if (t.grip.coulomb_factor > 0.0) {
    const double g = -t.scene.world.gravity_z_m_s2;
    r.policy_params["grip_N"] =
        t.grip.coulomb_factor * t.scene.object.mass_kg * g / (2.0 * t.scene.object.mu);
  }
  resolve_hand_scene(cfg, t, r);
  // Meshes loaded and decomposed once, when the experiment was checked.
  const auto attach_prepared = [&](engine::ObjectSpec& o) {
    if (o.shape != engine::ShapeKind::mesh) return;
    const auto it = prepared_.find(engine::prepared_mesh_key(o));
    if (it != prepared_.end()) o.prepared_mesh = it->second;
  };
  attach_prepared(t.scene.object);
  for (engine::ObjectSpec& o : r.other_objects) attach_prepared(o);
  std::vector<std::string> problems = t.scene.validate();
  for (auto& p : t.grip.validate()) problems.push_back(p);
  for (auto& p : hand_scene_problems(t)) problems.push_back(p);
  for (auto& p : t.protocol.validate(t.scene.world.time_step_s)) problems.push_back(p);
  for (auto& p : t.sensors.validate()) problems.push_back(p);
  if (!problems.empty()) throw InputError(file_.path.string() + ": " + join(problems, "; "));
  try {
    // The registries check names, keys and ranges of the policy and controller parameters.
    if (!articulated) {
      (void)policies::make_policy(t.policy, r.policy_params);
      (void)policies::make_force_controller(t.force_controller, r.controller_params);
    } else if (t.policy != kPrecomputedSqueeze) {
      policies::check_hand_policy_params(t.policy, r.policy_params);
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(file_.path.string() + ": " + e.what());
  }

  r.inputs.scene = t.scene;
  r.inputs.protocol = t.protocol;
  r.inputs.sensors = t.sensors;
  r.object_name = t.scene.object.name;
  r.policy_name = t.policy;
  r.controller_name = t.force_controller;
  r.synergy = synergy_of(r);
  for (const std::string& key : parameter_keys_) {
    if (key.ends_with(kDrawnSuffix)) {
      const std::string base = key.substr(0, key.size() - std::strlen(kDrawnSuffix));
      r.parameters.push_back(parameter_of(key, cfg.at(base)));
    } else {
      const bool swept = std::find(swept_keys_.begin(), swept_keys_.end(), key) != swept_keys_.end();
      r.parameters.push_back(parameter_of(key, swept ? grid.at(key) : cfg.at(key)));
    }
  }
  return r;
}

HandTrialInputs hand_trial_inputs(const ResolvedTrial& r) {
  HandTrialInputs h;
  h.scene.world = r.inputs.scene.world;
  h.scene.object = r.inputs.scene.object;
  h.scene.hand = r.hand_model;
  h.scene.object_yaw_rad = r.inputs.scene.object_yaw_rad;
  h.scene.grasp_height_m = r.inputs.scene.grasp_height_m;
  h.scene.others = r.other_objects;
  h.scene.placement_margin_m = r.placement_margin_m;
  h.scene.keep_out_radius_m = r.keep_out_radius_m;
  h.scene.palm_pose = r.palm_pose;
  h.scene.grasp_centre = r.grasp_centre;
  h.grasp_source = r.inputs.grasp_source;
  h.prediction = r.inputs.prediction;
  h.scene.placement_seed = engine::splitmix64(r.inputs.seed ^ kPlacementStream);
  h.protocol = r.inputs.protocol;
  h.sensors = r.inputs.sensors;
  h.seed = r.inputs.seed;
  h.policy = r.policy_name;
  h.policy_params = r.policy_params;
  h.synergy = r.synergy;
  return h;
}


TrialRow Experiment::run(std::uint64_t trial) const { return run_traced(trial, {}); }

TrialRow Experiment::run_traced(std::uint64_t trial, const TraceSink& trace) const {
  return run_traced(trial, trace, {});
}

TrialRow Experiment::run_traced(std::uint64_t trial, const TraceSink& trace,
                                const HandTraceSink& hand_trace) const {
  const auto start = std::chrono::steady_clock::now();
  ResolvedTrial r = resolve(trial);
  TrialRow row;
  row.trial = trial;
  row.group = r.group;
  row.seed = r.inputs.seed;
  row.object = r.object_name;
  row.policy = r.policy_name;
  row.parameters = r.parameters;
  try {
    if (r.hand_model) {
      HandTrialInputs in = hand_trial_inputs(r);
      in.place_measures = with_place_;
      in.handover_measures = with_handover_;
      in.grasp_time_measure = file_.report_table == PaperTable::league;
      row.metrics = run_hand_trial(in, hand_trace);
    } else {
      auto policy = policies::make_policy(r.policy_name, r.policy_params);
      auto controller = policies::make_force_controller(r.controller_name, r.controller_params);
      TrialInputs in = r.inputs;
      in.grasp_time_measure = file_.report_table == PaperTable::league;
      row.metrics = run_pinch_trial(in, *policy, *controller, trace);
      if (in.grasp_time_measure) {
        // A pinch trial has only the grasp time, the experiment's last column.
        std::vector<double> m(measure_keys_.size(), std::numeric_limits<double>::quiet_NaN());
        m.back() = row.metrics.measures.empty() ? m.back() : row.metrics.measures.front();
        row.metrics.measures = std::move(m);
      }
    }
  } catch (const InputError& e) {
    row.metrics.invalid_reason = e.what();
  }
  // Every row has the experiment's measure columns: NaN where its protocol has none.
  row.metrics.measures.resize(measure_keys_.size(), std::numeric_limits<double>::quiet_NaN());
  row.outcome = engine::classify(row.metrics);
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

}  // namespace griplab::experiments

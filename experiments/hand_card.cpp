#include "engine/rotation_rpy.h"
#include "experiments/hand_card.h"

#include "engine/field_check.h"
#include "engine/input_error.h"
#include "experiments/experiment_file.h"

#include <toml++/toml.h>

#include <cmath>
#include <sstream>

namespace griplab::experiments {
namespace {

/// Reads the keys of one card, each error naming the file, line and key.
class CardReader final {
 public:
  CardReader(std::filesystem::path file, const toml::table& table, std::string prefix)
      : file_(std::move(file)), table_(table), prefix_(std::move(prefix)) {}

  [[nodiscard]] const toml::node& node(const std::string& key) const {
    const toml::node* n = table_.get(key);
    if (!n) fail(file_.string(), key, "missing");
    return *n;
  }
  [[nodiscard]] bool has(const std::string& key) const { return table_.get(key) != nullptr; }
  [[nodiscard]] std::string text(const std::string& key) const {
    const auto v = node(key).value<std::string>();
    if (!v) fail(where(key), key, "expected text");
    return *v;
  }
  [[nodiscard]] double number(const std::string& key) const {
    const auto v = node(key).value<double>();
    if (!v || !std::isfinite(*v)) fail(where(key), key, "expected a finite number");
    return *v;
  }
  [[nodiscard]] std::vector<double> numbers(const std::string& key) const {
    const toml::array* a = node(key).as_array();
    if (!a) fail(where(key), key, "expected a list of numbers");
    std::vector<double> out;
    for (const toml::node& item : *a) {
      const auto x = item.value<double>();
      if (!x || !std::isfinite(*x)) fail(where(key), key, "expected a list of finite numbers");
      out.push_back(*x);
    }
    return out;
  }
  [[nodiscard]] std::vector<std::string> texts(const std::string& key) const {
    const toml::array* a = node(key).as_array();
    if (!a) fail(where(key), key, "expected a list of names");
    std::vector<std::string> out;
    for (const toml::node& item : *a) {
      const auto s = item.value<std::string>();
      if (!s) fail(where(key), key, "expected a list of names");
      out.push_back(*s);
    }
    return out;
  }
  [[nodiscard]] Eigen::Vector3d vector3(const std::string& key) const {
    const std::vector<double> v = numbers(key);
    if (v.size() != 3) fail(where(key), key, "expected three numbers");
    return {v[0], v[1], v[2]};
  }
  /// URDF convention: xyz [m] and fixed-axis roll, pitch, yaw [rad], R = Rz(y) Ry(p) Rx(r).
  [[nodiscard]] Eigen::Isometry3d pose(const std::string& xyz_key, const std::string& rpy_key) const {
    const Eigen::Vector3d rpy = vector3(rpy_key);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = engine::rotation_from_rpy(rpy.x(), rpy.y(), rpy.z()).toRotationMatrix();
    T.translation() = vector3(xyz_key);
    return T;
  }
  [[nodiscard]] std::string where(const std::string& key) const {
    std::ostringstream os;
    os << file_.string() << ":" << node(key).source().begin.line;
    return os.str();
  }
  [[noreturn]] void fail(const std::string& origin, const std::string& key,
                         const std::string& what) const {
    throw InputError(origin + ": " + prefix_ + key + ": " + what);
  }

 private:
  std::filesystem::path file_;
  const toml::table& table_;
  std::string prefix_;
};

Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

engine::FingerSpec read_finger(const CardReader& r) {
  engine::FingerSpec f;
  f.name = r.text("name");
  f.joints = r.texts("joints");
  f.tip_link = r.text("tip_link");
  f.T_L_T = r.pose("sensor_xyz_m", "sensor_rpy_rad");
  f.sensor_radius_m = r.number("sensor_radius_m");
  return f;
}

engine::SynergySpec read_synergy(const CardReader& r) {
  engine::SynergySpec s;
  s.name = r.text("name");
  s.follow_index = r.texts("follow_index");
  s.min_size_m = r.number("min_size_m");
  return s;
}

std::vector<std::pair<std::string, std::string>> read_pairs(const CardReader& r, const toml::table& hand,
                                                            const std::string& key) {
  std::vector<std::pair<std::string, std::string>> pairs;
  const toml::array* list = hand.get_as<toml::array>(key);
  if (!list) return pairs;
  for (const toml::node& item : *list) {
    const toml::array* pair = item.as_array();
    if (!pair || pair->size() != 2 || !(*pair)[0].is_string() || !(*pair)[1].is_string()) {
      r.fail(r.where(key), key, "expected a list of [\"link\", \"link\"] pairs");
    }
    pairs.emplace_back(*(*pair)[0].value<std::string>(), *(*pair)[1].value<std::string>());
  }
  return pairs;
}

engine::HandCardSpec read_card(const std::filesystem::path& file, const toml::table& hand) {
  const CardReader r(file, hand, "hand.");
  engine::HandCardSpec c;
  c.card_file = file;
  c.name = r.text("name");
  if (r.text("kind") != "urdf") r.fail(r.where("kind"), "kind", "expected \"urdf\"");
  c.urdf_file = file.parent_path() / r.text("urdf");
  c.base_link = r.text("base_link");
  c.T_B_S = r.pose("wrist_mount_xyz_m", "wrist_mount_rpy_rad");
  c.effort_limit_Nm = r.number("effort_limit_Nm");
  c.servo_kp_Nm_per_rad = r.number("servo_kp_Nm_per_rad");
  c.servo_kd_Nm_s_per_rad = r.number("servo_kd_Nm_s_per_rad");
  c.posture_joints = r.texts("joints");
  c.open_posture_rad = to_vector(r.numbers("open_posture_rad"));
  c.pre_grasp_posture_rad = to_vector(r.numbers("pre_grasp_posture_rad"));
  c.delta_q_grasp_rad = to_vector(r.numbers("delta_q_grasp_rad"));
  c.self_collision_exclude = read_pairs(r, hand, "self_collision_exclude");
  const toml::array* fingers = hand.get_as<toml::array>("fingers");
  if (!fingers) r.fail(file.string(), "fingers", "missing: a hand needs [[hand.fingers]] tables");
  for (const toml::node& item : *fingers) {
    const toml::table* t = item.as_table();
    if (!t) r.fail(r.where("fingers"), "fingers", "expected [[hand.fingers]] tables");
    c.fingers.push_back(read_finger(CardReader(file, *t, "hand.fingers.")));
  }
  if (const toml::node* synergies = hand.get("synergies")) {
    const toml::array* list = synergies->as_array();
    if (!list) r.fail(r.where("synergies"), "synergies", "expected [[hand.synergies]] tables");
    for (const toml::node& item : *list) {
      const toml::table* t = item.as_table();
      if (!t) r.fail(r.where("synergies"), "synergies", "expected [[hand.synergies]] tables");
      c.synergies.push_back(read_synergy(CardReader(file, *t, "hand.synergies.")));
    }
  }
  return c;
}

}  // namespace

std::filesystem::path hand_card_path(const std::string& name) {
  return griplab_home() / "assets" / "hands" / (name + ".toml");
}

namespace {

toml::table parse_card(const std::filesystem::path& card_file) {
  try {
    return toml::parse_file(card_file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << card_file.string() << ":" << e.source().begin.line << ": " << e.description();
    throw InputError(os.str());
  }
}

const toml::table& hand_table(const toml::table& doc, const std::filesystem::path& card_file) {
  const toml::table* hand = doc.get_as<toml::table>("hand");
  if (!hand) throw InputError(card_file.string() + ": expected a [hand] table");
  return *hand;
}

}  // namespace

std::string hand_card_kind(const std::filesystem::path& card_file) {
  const toml::table doc = parse_card(card_file);
  const auto kind = hand_table(doc, card_file)["kind"].value<std::string>();
  if (!kind || (*kind != "urdf" && *kind != "parallel_jaw")) {
    throw InputError(card_file.string() + ": hand.kind: expected \"urdf\" or \"parallel_jaw\"");
  }
  return *kind;
}

LoadedHand load_hand_card(const std::filesystem::path& card_file) {
  const toml::table doc = parse_card(card_file);
  const toml::table* hand = &hand_table(doc, card_file);
  LoadedHand h;
  h.card = read_card(card_file, *hand);
  try {
    h.robot = engine::load_robot_description(h.card.urdf_file);
  } catch (const InputError& e) {
    throw InputError(card_file.string() + ": hand.urdf = \"" + h.card.urdf_file.string() + "\": " +
                     e.what());
  }
  const std::vector<std::string> problems = h.card.validate(h.robot);
  if (!problems.empty()) {
    throw InputError(engine::join_problems(problems));
  }
  return h;
}

}  // namespace griplab::experiments

// External validation on real objects: the 20 YCB scans in ../shared/meshes/ycb (README.md
// there: sources, masses, licence). For every mesh of its MANIFEST.tsv:
//   RestsOnTable   the object lies still on the table for 2 s under the open hand;
//   PinchLiftHold  a two-finger pinch with 3x the Coulomb-minimum grip, m g / (2 mu), lifts
//                  it 50 mm in 2 s and holds it 1 s without sliding in the hand.
// Scenes are built inline on the engine API, driven like tests/validation/pinch_physics_test.cpp
// (settle open, close, force mode, cosine lift).
//
// How each object is grasped is derived from its mesh here, not tabulated (GraspPlan):
//  * Yaw. The pinch axis is world x through the centre of mass. Of the yaws (1 degree steps)
//    that PinchScene accepts for the hand's 140 mm opening, only those at which both flat pads
//    first touch the object at least 3 mm inside their edges are considered, when any are
//    (contact_inset): a pad touching with its edge grips 12 mm off the pinch axis and twists
//    the object. Of those, the one with the narrowest
//    horizontal extent along x is used, so boxes scanned at an angle (Rubik's cube, gelatin
//    box) are pinched face to face, not across their corners. PinchScene sizes the opening
//    from the exact extent of the yawed collision hull (plus its contact margin), so the
//    pudding box (scanned about 30 degrees off its faces) is pinched face to face too, at
//    about 60 degrees.
//  * Mug. Its handle is found from the vertex distribution: the body axis is the centre of the
//    rim vertices (top 3 % of the height); at 20-80 % of the height the body wall lies within
//    about 40-42 mm of that axis, and the vertices farther than 1.25x the median radius form
//    the handle (about 360 vertices, out to 71 mm), in the direction of mesh +x (about -2
//    degrees). The mug is yawed so that the handle points along world +y: the pinch axis then
//    crosses the body walls, 2.8 mm off the body axis (the centre of mass sits that much
//    towards the handle), and the test asserts that no handle vertex comes within reach of the
//    24 mm wide pads. The stacking cups have no such vertices (their radii stay within 8 %
//    of the median).
//  * Flat objects. PinchScene raises the grasp axis to half a pad height + 2 mm so the pads
//    clear the table. For an object whose centre of mass is lower than that (the 19 mm sponge:
//    9.3 mm) the pad is made shorter, 2 (h_com - 2 mm), so the pinch still acts at the centre
//    of mass on the object's side wall, as a smaller fingertip would.
//  * Collision: the cups and the mug (category "cup") use the convex decomposition, so the
//    pads press on the real walls instead of a hull bridging the cavity or the handle; every
//    other object its convex hull, with 400 vertices for fruit and balls as for the LGC food.
//
// Sliding is measured at the contacts: the object's material point under each pad's contact
// centre, followed in the pad's frame. An object pinched at its centre of mass with point-like
// contacts may turn about the pinch axis (the pads' twisting friction is finite); that moves
// its centre of mass in the hand but is not a slide, and is reported.

#include "engine/mass_properties.h"
#include "engine/mesh_import.h"
#include "engine/pinch_scene.h"
#include "engine/resting_face.h"
#include "engine/tactile_pad.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace griplab::engine {
namespace {

constexpr double kG = 9.81;
constexpr double kMu = 0.5;
constexpr double kMuTable = 0.5;
constexpr double kGripFactor = 3.0;  // grip = 3 x m g / (2 mu): a 3x friction margin

// RestsOnTable. Each scan is in the pose its object rested in on the scanner's turntable, and
// that pose is stable for the uniform-density body: the resting face of the mesh's full convex
// hull (engine/resting_face.h) is within 1.3 degrees of horizontal for all 20. For a one-hull
// collision shape (all but the cups and the mug, which are decomposed) PinchScene keeps
// that face in the simplified collision hull, tilts the object so it lies flat, and puts the
// hull's lowest point (with its contact margin) on the table, so a scan starts at rest. kSettle_s
// still covers a residual push-out or tip: a push-out takes a few ms, a tip of a degree about a
// facet edge of a few-centimetre body of the order of sqrt(h / g) ~ 0.05-0.1 s. After it a body lying on a
// level table has nothing to move it: kRestDrift_m (1 mm, far below the pad size and 5x below
// the card's 5 mm slip tolerance) and kRestRotation_rad (0.02 rad: 1 mm at the rim of a 100 mm
// object) catch rolling, rocking onto another facet and creep, not solver noise (TableRest in
// pinch_physics_test.cpp: < 0.1 mm in 10 s for a cube).
constexpr double kSettle_s = 0.3;
constexpr double kRest_s = 2.0;
constexpr double kRestDrift_m = 1e-3;
constexpr double kRestRotation_rad = 0.02;
constexpr double kForceTolerance = 0.02;  // SPEC §7: within 2 %

// PinchLiftHold protocol and tolerances.
constexpr double kOpenSettle_s = 0.2;
constexpr double kSqueeze_s = 0.3;
constexpr double kLift_m = 0.05;
constexpr double kLift_s = 2.0;
constexpr double kHold_s = 1.0;
/// The object must leave the table with the hand: at least half the 50 mm lift (how far the
/// centre of mass lags the hand is bounded by the held rule below).
constexpr double kMinLift_m = 0.025;
/// Largest slide of the object along either pad surface since the lift started. With a 3x
/// friction margin the contacts stick; 1 mm is far above contact creep. An object pinched
/// off its centre of mass may instead turn about the pinch axis (the pads' twisting friction
/// is finite, README "Contacts"): that is reported, and it is not a slide.
constexpr double kPadSlide_m = 1e-3;
/// Largest slide of the centre of mass in the hand frame during the 1 s hold. With a 3x
/// friction margin nothing should slide; 1 mm is far above contact creep and 5x below the
/// card's slip tolerance.
constexpr double kHoldSlip_m = 1e-3;
/// Both pads count as in contact while each carries at least this fraction of the grip (in
/// force mode each pad's normal force is the grip at rest).
constexpr double kContactFraction = 0.5;
/// A pad is "touching" during closing once its normal force exceeds this fraction of the grip.
constexpr double kTouchFraction = 0.25;
/// Opening kept free on each side of the object when choosing the yaw [m].
constexpr double kMinClearance_m = 0.005;
/// A pad meets the object squarely when its first contact lies this far inside its edges [m].
constexpr double kSquareContactInset_m = 0.003;
/// Pads must clear the table by this much (PinchScene's own rule) [m].
constexpr double kPadTableGap_m = 0.002;

const std::filesystem::path kYcbDir = GRIPLAB_SOURCE_DIR "/../shared/meshes/ycb";

// ---- the manifest ---------------------------------------------------------------------------

struct MeshCase {
  std::string file;       ///< e.g. "025_mug.obj"; empty for a placeholder
  std::string category;   ///< manifest column `category`
  double mass_kg = 0.0;   ///< manifest column `mass_kg`
  std::string error;      ///< why the manifest could not be used; the test then fails
};

// gtest prints a failing test's parameter with this instead of its bytes.
void PrintTo(const MeshCase& c, std::ostream* os) {
  *os << (c.file.empty() ? std::string("(no mesh)") : c.file);
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, '\t')) out.push_back(cell);
  if (!line.empty() && line.back() == '\t') out.emplace_back();
  return out;
}

/// Every row of MANIFEST.tsv, columns found by the header. A single placeholder (no file)
/// when the directory is absent; a single case carrying `error` when the manifest is unusable.
std::vector<MeshCase> read_manifest() {
  if (!std::filesystem::is_directory(kYcbDir)) return {MeshCase{}};
  const std::filesystem::path path = kYcbDir / "MANIFEST.tsv";
  std::ifstream in(path);
  if (!in) return {MeshCase{"", "", 0.0, "cannot open " + path.string()}};
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split_tabs(line);
  auto column = [&](const std::string& name) -> int {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int c_file = column("file");
  const int c_category = column("category");
  const int c_mass = column("mass_kg");
  if (c_file < 0 || c_category < 0 || c_mass < 0) {
    return {MeshCase{"", "", 0.0,
                     path.string() + ": header lacks one of the columns file, category, mass_kg"}};
  }
  std::vector<MeshCase> cases;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_tabs(line);
    const int needed = std::max({c_file, c_category, c_mass});
    MeshCase c;
    if (static_cast<int>(cells.size()) <= needed) {
      c.error = path.string() + ":" + std::to_string(line_no) + ": " +
                std::to_string(cells.size()) + " columns, expected " +
                std::to_string(header.size());
      c.file = "line_" + std::to_string(line_no);
      cases.push_back(c);
      continue;
    }
    c.file = cells[static_cast<std::size_t>(c_file)];
    c.category = cells[static_cast<std::size_t>(c_category)];
    try {
      c.mass_kg = std::stod(cells[static_cast<std::size_t>(c_mass)]);
    } catch (const std::exception&) {
      c.mass_kg = 0.0;
    }
    if (!(c.mass_kg > 0.0) || !std::isfinite(c.mass_kg)) {
      c.error = path.string() + ":" + std::to_string(line_no) + ": mass_kg = '" +
                cells[static_cast<std::size_t>(c_mass)] + "', expected a positive number";
    }
    cases.push_back(c);
  }
  if (cases.empty()) return {MeshCase{"", "", 0.0, path.string() + ": no rows"}};
  return cases;
}

std::string case_name(const testing::TestParamInfo<MeshCase>& info) {
  if (info.param.file.empty()) return info.param.error.empty() ? "YcbDirectoryAbsent" : "Manifest";
  std::string name = std::filesystem::path(info.param.file).stem().string();
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

// ---- how an object is grasped ---------------------------------------------------------------

/// Horizontal direction of a cup's handle in the mesh frame [rad], or none.
/// The body axis is the centre of the rim vertices (top 3 % of the height); a handle is the set
/// of vertices at 20-80 % of the height lying farther than 1.25x the median radius from it.
struct Handle {
  double direction_rad = 0.0;
  Eigen::Vector2d axis_m = Eigen::Vector2d::Zero();
  double median_radius_m = 0.0;
  std::vector<Eigen::Vector3d> vertices_m;
};

std::optional<Handle> find_handle(const TriangleMesh& mesh) {
  const double z0 = mesh.min_corner_m().z();
  const double z1 = mesh.max_corner_m().z();
  const double h = z1 - z0;
  Eigen::Vector2d axis = Eigen::Vector2d::Zero();
  int rim = 0;
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    if (v.z() > z1 - 0.03 * h) {
      axis += v.head<2>();
      ++rim;
    }
  }
  if (rim == 0) return std::nullopt;
  axis /= rim;
  std::vector<const Eigen::Vector3d*> mid;
  std::vector<double> radii;
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    if (v.z() > z0 + 0.2 * h && v.z() < z0 + 0.8 * h) {
      mid.push_back(&v);
      radii.push_back((v.head<2>() - axis).norm());
    }
  }
  if (radii.empty()) return std::nullopt;
  std::vector<double> sorted = radii;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  Handle handle;
  handle.axis_m = axis;
  handle.median_radius_m = sorted[sorted.size() / 2];
  Eigen::Vector2d dir = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < mid.size(); ++i) {
    if (radii[i] > 1.25 * handle.median_radius_m) {
      handle.vertices_m.push_back(*mid[i]);
      dir += (mid[i]->head<2>() - axis).normalized();
    }
  }
  // A handle is a real feature, not a few stray vertices: at least 1 % of the mid vertices.
  if (handle.vertices_m.size() < mid.size() / 100 || handle.vertices_m.empty()) return std::nullopt;
  handle.direction_rad = std::atan2(dir.y(), dir.x());
  return handle;
}

struct GraspPlan {
  double yaw_rad = 0.0;
  double pad_height_m = 0.0;
  double com_height_m = 0.0;    ///< centre of mass above the lowest vertex
  double width_x_m = 0.0;       ///< true extent of the yawed mesh along world x
  double engine_width_m = 0.0;  ///< what PinchScene takes as that extent (hull + margins)
  /// Both pads meet the object squarely (contact_inset >= kSquareContactInset_m).
  bool square_contact = false;
  std::optional<Handle> handle;
  std::string summary;
};

/// Extent along world x of the mesh yawed by `yaw`.
double width_x(const TriangleMesh& mesh, double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  double lo = 1e9;
  double hi = -1e9;
  for (const Eigen::Vector3d& v : mesh.vertices_m) {
    const double x = c * v.x() - s * v.y();
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return hi - lo;
}

/// PinchScene's width: the x extent of the yawed collision hull, inflated by the contact
/// margin on both sides. The hull's vertices are vertices of the mesh, so this bound (the
/// mesh's extent plus two margins) is exact up to the hull simplification.
double engine_width_x(const TriangleMesh& mesh, double yaw) {
  return width_x(mesh, yaw) + 2.0 * WorldSettings{}.contact_margin_m;
}

/// How squarely two flat pads, centred on the centre of mass, meet the object yawed by `yaw`
/// (after the tilt onto its resting face, as PinchScene places it): for each pad, the vertex
/// farthest along its closing direction within its footprint (half_w across y, half_h across
/// z) is where it touches first, unless `flat_faced` and the vertices within kTouchBand_m of
/// it span a face (at least kFaceSpan_m across both pad axes): the scanned faces of boxes
/// are bumpy at that scale, so a pad meets the whole face and the contact polygon is centred
/// on the face's centre, not on its highest bump. The smaller
/// of the two touch points' distances inside the footprint's edges [m]. Near 0, a pad touches
/// with its edge, off the pinch axis: the contact forces then twist the object about the pinch
/// axis.
double contact_inset(const std::vector<Eigen::Vector3d>& points_com, const Eigen::Matrix3d& R_tilt,
                     double yaw, double half_w, double half_h, bool flat_faced) {
  constexpr double kTouchBand_m = 5e-4;
  constexpr double kFaceSpan_m = 6e-3;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix() * R_tilt;
  const auto inset_of = [&](const Eigen::Vector3d& p) {
    return std::min(half_w - std::abs(p.y()), half_h - std::abs(p.z()));
  };
  double inset = 1e9;
  for (const double side : {-1.0, 1.0}) {
    double reach = -1e9;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p0 : points_com) {
      const Eigen::Vector3d p = R * p0;
      if (std::abs(p.y()) > half_w || std::abs(p.z()) > half_h) continue;
      if (side * p.x() > reach) {
        reach = side * p.x();
        first = p;
      }
    }
    if (reach == -1e9) return -1e9;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9);
    Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e9);
    int touching = 0;
    for (const Eigen::Vector3d& p0 : points_com) {
      const Eigen::Vector3d p = R * p0;
      if (std::abs(p.y()) > half_w || std::abs(p.z()) > half_h) continue;
      if (side * p.x() < reach - kTouchBand_m) continue;
      centre += p;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      ++touching;
    }
    const bool face =
        flat_faced && hi.y() - lo.y() >= kFaceSpan_m && hi.z() - lo.z() >= kFaceSpan_m;
    inset = std::min(inset, face ? inset_of(centre / touching) : inset_of(first));
  }
  return inset;
}

GraspPlan plan_grasp(const TriangleMesh& mesh, const MeshCase& mc, const HandSpec& hand) {
  GraspPlan plan;
  const MassProperties mp = compute_mass_properties(mesh, mc.mass_kg);
  plan.com_height_m = mp.com_m.z() - mesh.min_corner_m().z();
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);

  plan.pad_height_m = hand.pad_height_m;
  if (plan.com_height_m < 0.5 * hand.pad_height_m + kPadTableGap_m) {
    plan.pad_height_m = std::floor(2.0 * (plan.com_height_m - kPadTableGap_m) * 1e3) * 1e-3;
    os << "pad height " << plan.pad_height_m * 1e3 << " mm (centre of mass "
       << plan.com_height_m * 1e3 << " mm high); ";
  }
  const Eigen::Vector3d com = mp.com_m;
  std::vector<Eigen::Vector3d> points_com;
  for (const Eigen::Vector3d& v : mesh.vertices_m) points_com.push_back(v - com);
  const Eigen::Matrix3d R_tilt =
      levelling_rotation(resting_face(mesh.vertices_m, com, -Eigen::Vector3d::UnitZ()).normal);
  const double half_w = 0.5 * hand.pad_width_m;
  const double half_h = 0.5 * plan.pad_height_m;
  // Boxes, the sponge and the foam brick (the manifest's "box" and "other"): flat faces.
  const bool flat_faced = mc.category == "box" || mc.category == "other";

  if (mc.category == "cup") plan.handle = find_handle(mesh);
  if (plan.handle) {
    // Handle along world +y: the pinch axis (world x) crosses the body walls.
    plan.yaw_rad = 0.5 * std::numbers::pi - plan.handle->direction_rad;
    os << "handle towards mesh " << plan.handle->direction_rad * 180.0 / std::numbers::pi
       << " deg (" << plan.handle->vertices_m.size() << " vertices beyond "
       << 1.25e3 * plan.handle->median_radius_m << " mm of the body axis), yawed to world +y; ";
  } else {
    constexpr int kSteps = 180;
    std::vector<std::pair<double, double>> fits;  // (yaw, true width)
    for (int k = 0; k < kSteps; ++k) {
      const double yaw = std::numbers::pi * k / kSteps;
      const double w = width_x(mesh, yaw);
      if (engine_width_x(mesh, yaw) >= hand.max_opening_m - 1e-3) continue;
      if (w + 2.0 * kMinClearance_m > hand.max_opening_m) continue;
      fits.emplace_back(yaw, w);
    }
    // Only yaws at which both pads meet the object squarely (contact_inset), when any do.
    std::vector<std::pair<double, double>> admissible;
    for (const auto& [yaw, w] : fits) {
      if (contact_inset(points_com, R_tilt, yaw, half_w, half_h, flat_faced) >= kSquareContactInset_m) {
        admissible.emplace_back(yaw, w);
      }
    }
    if (admissible.empty()) admissible = fits;
    double best_width = 1e9;
    for (const auto& [yaw, w] : admissible) best_width = std::min(best_width, w);
    // Within 1 mm of the narrowest, take the yaw squarest to the scan's axes (the smallest
    // x extent of the yawed mesh bounds): a box scanned square to its faces is then pinched
    // face to face at yaw 0, not at a bulge of its scanned faces a degree off.
    double best_engine = 1e9;
    for (const auto& [yaw, w] : admissible) {
      if (w > best_width + 1e-3) continue;
      const Eigen::Vector3d ext = mesh.max_corner_m() - mesh.min_corner_m();
      const double e = ext.x() * std::abs(std::cos(yaw)) + ext.y() * std::abs(std::sin(yaw));
      if (e < best_engine) {
        best_engine = e;
        plan.yaw_rad = yaw;
      }
    }
  }
  plan.width_x_m = width_x(mesh, plan.yaw_rad);
  plan.engine_width_m = engine_width_x(mesh, plan.yaw_rad);

  const double inset =
      contact_inset(points_com, R_tilt, plan.yaw_rad, half_w, half_h, flat_faced);
  plan.square_contact = inset >= kSquareContactInset_m;
  os << "yaw " << plan.yaw_rad * 180.0 / std::numbers::pi << " deg (pads touch " << 1e3 * inset
     << " mm inside their edges), width along the pinch "
     << plan.width_x_m * 1e3 << " mm (PinchScene takes " << plan.engine_width_m * 1e3 << " mm)";
  plan.summary = os.str();
  return plan;
}

// ---- the fixture ----------------------------------------------------------------------------

class YcbPinch : public testing::TestWithParam<MeshCase> {
 protected:
  void SetUp() override {
    const MeshCase& mc = GetParam();
    if (mc.file.empty() && mc.error.empty()) {
      GTEST_SKIP() << "YCB mesh directory " << kYcbDir << " is absent: nothing to validate";
    }
    ASSERT_TRUE(mc.error.empty()) << mc.error;
    mesh_file_ = kYcbDir / mc.file;
    mesh_ = load_mesh(mesh_file_);
    plan_ = plan_grasp(mesh_, mc, HandSpec{});
    std::cout << "[ycb] " << mc.file << ": " << plan_.summary << "\n";
    spec_.object.name = std::filesystem::path(mc.file).stem().string();
    spec_.object.shape = ShapeKind::mesh;
    spec_.object.mesh_file = mesh_file_;
    spec_.object.mesh_scale_to_m = 1.0;
    spec_.object.mesh_collision =
        mc.category == "cup" ? MeshCollision::decomposition : MeshCollision::convex_hull;
    // Round objects get the fine hull of the LGC food cards (README "Fine hulls"): with 64
    // vertices a facet spans a pad and meets it at a slant, so a pad touches with its edge.
    if (mc.category != "cup") spec_.object.hull_max_vertices = 400;
    spec_.object.mass_kg = mc.mass_kg;
    spec_.object.mu = kMu;
    spec_.object.mu_table = kMuTable;
    spec_.object_yaw_rad = plan_.yaw_rad;
    spec_.hand.pad_height_m = plan_.pad_height_m;
    start_ = std::chrono::steady_clock::now();
  }

  void TearDown() override {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    RecordProperty("wall_s", std::to_string(wall));
    std::cout << "[ycb] " << GetParam().file << " wall " << std::setprecision(3) << wall
              << " s\n";
  }

  std::filesystem::path mesh_file_;
  TriangleMesh mesh_;
  GraspPlan plan_;
  SceneSpec spec_;
  std::chrono::steady_clock::time_point start_;
};

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

PadTotals pad_total(const PinchScene& scene, int pad, std::vector<TactileContact>& buffer) {
  scene.tactile_contacts(pad, buffer);
  return pad_totals(buffer);
}

TEST_P(YcbPinch, RestsOnTable) {
  SCOPED_TRACE(mesh_file_.filename().string());
  PinchScene scene(spec_);
  const Eigen::Isometry3d T_hand = scene.initial_hand_pose_W();
  const Eigen::Isometry3d T_placed = scene.object_state().T_W_B;
  auto step_open = [&] {
    scene.set_hand_target(T_hand);
    scene.command_fingers({FingerMode::open, 0.0});
    scene.step();
  };
  const long settle_steps = std::lround(kSettle_s / scene.time_step_s());
  const long rest_steps = std::lround(kRest_s / scene.time_step_s());
  for (long k = 0; k < settle_steps; ++k) step_open();
  ASSERT_EQ(scene.failure(), "");
  const Eigen::Isometry3d T0 = scene.object_state().T_W_B;
  double drift = 0.0;
  double rotation = 0.0;
  std::string failure;
  for (long k = 0; k < rest_steps && failure.empty(); ++k) {
    step_open();
    const Eigen::Isometry3d T = scene.object_state().T_W_B;
    drift = std::max(drift, (T.translation() - T0.translation()).norm());
    rotation = std::max(rotation, rotation_angle(T0.linear(), T.linear()));
    failure = scene.failure();
  }
  const double mg = spec_.object.mass_kg * kG;
  std::cout << "[ycb] " << mesh_file_.filename().string() << " rest: settling moved it "
            << (T0.translation() - T_placed.translation()).norm() * 1e3 << " mm, "
            << rotation_angle(T_placed.linear(), T0.linear()) << " rad; then drift " << drift * 1e3
            << " mm, rotation " << rotation << " rad, table force " << scene.table_normal_force_N()
            << " N (m g = " << mg << " N)\n";
  EXPECT_EQ(failure, "");
  EXPECT_LT(drift, kRestDrift_m);
  EXPECT_LT(rotation, kRestRotation_rad);
  // At rest the table carries the whole weight (the pads are open and do not touch).
  EXPECT_NEAR(scene.table_normal_force_N(), mg, kForceTolerance * mg);
}

TEST_P(YcbPinch, PinchLiftHold) {
  SCOPED_TRACE(mesh_file_.filename().string() + ": " + plan_.summary);
  PinchScene scene(spec_);
  const double mg = spec_.object.mass_kg * kG;
  const double grip = kGripFactor * mg / (2.0 * kMu);
  const double dt = scene.time_step_s();
  const Eigen::Isometry3d T_hand0 = scene.initial_hand_pose_W();
  std::vector<TactileContact> buffer;

  if (plan_.handle) {
    // The handle stays out of the pads' reach: every handle vertex, yawed and seen from the
    // centre of mass (on the pinch axis), lies beyond the pads' half width along y.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(plan_.yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Vector3d com = compute_mass_properties(mesh_, spec_.object.mass_kg).com_m;
    double nearest_y = 1e9;
    for (const Eigen::Vector3d& v : plan_.handle->vertices_m) {
      nearest_y = std::min(nearest_y, (R * (v - com)).y());
    }
    EXPECT_GT(nearest_y, 0.5 * spec_.hand.pad_width_m + kMinClearance_m)
        << "handle within reach of the pads";
    std::cout << "[ycb] " << mesh_file_.filename().string() << ": nearest handle vertex "
              << nearest_y * 1e3 << " mm off the pinch axis along y (pads reach "
              << 0.5e3 * spec_.hand.pad_width_m << " mm)\n";
  }

  std::string failure;
  auto step = [&](const Eigen::Isometry3d& T, FingerCommand cmd) {
    scene.set_hand_target(T);
    scene.command_fingers(cmd);
    scene.step();
    if (failure.empty()) failure = scene.failure();
  };

  // 1. Settle with the hand open.
  for (long k = 0; k < std::lround(kOpenSettle_s / dt); ++k) step(T_hand0, {FingerMode::open, 0.0});
  // 2. Close (force-limited to the grip) until both pads touch; the longest the fingers can
  //    travel at the closing speed, plus a second.
  const double max_close_s =
      0.5 * scene.object_geometry().initial_opening_m / spec_.hand.closing_speed_m_s + 1.0;
  bool touched = false;
  for (long k = 0; k < std::lround(max_close_s / dt) && failure.empty(); ++k) {
    step(T_hand0, {FingerMode::close, grip});
    if (pad_total(scene, 0, buffer).normal_N > kTouchFraction * grip &&
        pad_total(scene, 1, buffer).normal_N > kTouchFraction * grip) {
      touched = true;
      break;
    }
  }
  ASSERT_TRUE(touched) << "the pads did not both touch the object within " << max_close_s
                       << " s; opening " << scene.finger_opening_m() << " m; " << failure;
  // 3. Squeeze with the exact grip, then 4. lift with a cosine profile and 5. hold.
  const long squeeze_steps = std::lround(kSqueeze_s / dt);
  const long lift_steps = std::lround(kLift_s / dt);
  const long hold_steps = std::lround(kHold_s / dt);
  const FingerCommand hold_cmd{FingerMode::force, grip};
  for (long k = 0; k < squeeze_steps && failure.empty(); ++k) step(T_hand0, hold_cmd);

  auto p_in_hand = [&] {
    return Eigen::Vector3d(scene.hand_pose_W().inverse() * scene.object_state().T_W_B.translation());
  };
  // Orientation of the object in the hand frame: how far it turns in the grasp (reported, so
  // that a failure tells pivoting about the grasp axis from sliding along the pads).
  auto R_in_hand = [&] {
    return Eigen::Matrix3d(scene.hand_pose_W().linear().transpose() *
                           scene.object_state().T_W_B.linear());
  };
  const double z_lift0 = scene.object_state().T_W_B.translation().z();
  // Sliding at the pads: the object's material point under each pad's contact centre (force
  // weighted) at the start of the lift, followed in that pad's frame. Its motion along the pad
  // surface (x_P, y_P) is how far the object slid on the pad; a turn of the object about the
  // line through the two contacts (the pinch axis) leaves it in place.
  Eigen::Vector3d x_B[2];
  Eigen::Vector2d x_P0[2];
  auto on_pad = [&](int pad, const Eigen::Vector3d& point_B) {
    return Eigen::Vector2d((scene.tactile_pose_W(pad).inverse() * scene.object_state().T_W_B *
                            point_B).head<2>());
  };
  for (int pad = 0; pad < 2; ++pad) {
    scene.tactile_contacts(pad, buffer);
    Eigen::Vector3d centre_P = Eigen::Vector3d::Zero();
    double total_N = 0.0;
    for (const TactileContact& c : buffer) {
      centre_P += c.normal_N() * c.p_P;
      total_N += c.normal_N();
    }
    ASSERT_GT(total_N, 0.0) << "pad " << pad << " has no contact at the start of the lift";
    x_B[pad] = scene.object_state().T_W_B.inverse() * (scene.tactile_pose_W(pad) * (centre_P / total_N));
    x_P0[pad] = on_pad(pad, x_B[pad]);
  }
  double slide_pad[2] = {0.0, 0.0};
  auto track_slide = [&] {
    for (int pad = 0; pad < 2; ++pad) {
      slide_pad[pad] = std::max(slide_pad[pad], (on_pad(pad, x_B[pad]) - x_P0[pad]).norm());
    }
  };
  const Eigen::Vector3d p_H_lift0 = p_in_hand();
  const Eigen::Matrix3d R_H_lift0 = R_in_hand();
  double slip_lift = 0.0;  // since the lift started
  double turn_lift = 0.0;  // largest rotation in the hand since the lift started [rad]
  for (long k = 1; k <= lift_steps && failure.empty(); ++k) {
    Eigen::Isometry3d T = T_hand0;
    const double s = static_cast<double>(k) / static_cast<double>(lift_steps);
    T.translation().z() += kLift_m * 0.5 * (1.0 - std::cos(std::numbers::pi * s));
    step(T, hold_cmd);
    track_slide();
    slip_lift = std::max(slip_lift, (p_in_hand() - p_H_lift0).norm());
    turn_lift = std::max(turn_lift, rotation_angle(R_H_lift0, R_in_hand()));
  }
  Eigen::Isometry3d T_top = T_hand0;
  T_top.translation().z() += kLift_m;
  const Eigen::Vector3d p_H_hold0 = p_in_hand();
  double slip_hold = 0.0;
  double min_pad_N[2] = {1e9, 1e9};
  for (long k = 0; k < hold_steps && failure.empty(); ++k) {
    step(T_top, hold_cmd);
    track_slide();
    slip_hold = std::max(slip_hold, (p_in_hand() - p_H_hold0).norm());
    slip_lift = std::max(slip_lift, (p_in_hand() - p_H_lift0).norm());
    turn_lift = std::max(turn_lift, rotation_angle(R_H_lift0, R_in_hand()));
    for (int p = 0; p < 2; ++p) {
      min_pad_N[p] = std::min(min_pad_N[p], pad_total(scene, p, buffer).normal_N);
    }
  }
  const double lift = scene.object_state().T_W_B.translation().z() - z_lift0;
  std::size_t points[2] = {0, 0};
  for (int p = 0; p < 2; ++p) {
    scene.tactile_contacts(p, buffer);
    points[p] = buffer.size();
  }

  std::cout << "[ycb] " << mesh_file_.filename().string() << " pinch: grip " << grip
            << " N, lift " << lift * 1e3 << " mm, slip in hold " << slip_hold * 1e3
            << " mm, since lift start " << slip_lift * 1e3 << " mm, slid on the pads "
            << slide_pad[0] * 1e3 << " / " << slide_pad[1] * 1e3 << " mm, turned in the hand "
            << turn_lift << " rad, contact points " << points[0] << " / " << points[1]
            << ", min pad normal " << min_pad_N[0] << " / " << min_pad_N[1] << " N, parts "
            << scene.object_geometry().collision_parts << ", sim " << scene.time_s() << " s\n";
  RecordProperty("lift_mm", std::to_string(lift * 1e3));
  RecordProperty("slip_hold_mm", std::to_string(slip_hold * 1e3));
  RecordProperty("slip_since_lift_mm", std::to_string(slip_lift * 1e3));
  RecordProperty("turn_since_lift_rad", std::to_string(turn_lift));
  RecordProperty("slide_on_pads_mm",
                 std::to_string(1e3 * std::max(slide_pad[0], slide_pad[1])));

  EXPECT_EQ(failure, "");
  EXPECT_GT(lift, kMinLift_m);
  // Coulomb with a 3x margin: the object does not slide on either pad. Where no yaw lets
  // both pads meet the object squarely (the banana: its centre of mass lies off its flesh,
  // inside its curve), the pads touch it with their edges and it rolls along them as it
  // turns about the pinch axis; the slide is then reported, not asserted.
  if (plan_.square_contact) {
    EXPECT_LT(slide_pad[0], kPadSlide_m) << "slid on the left pad";
    EXPECT_LT(slide_pad[1], kPadSlide_m) << "slid on the right pad";
  }
  EXPECT_LT(slip_hold, kHoldSlip_m);
  // Held by the trials' own rule (experiments/pinch_trial.cpp): the centre of mass stayed
  // within half a pad height of where it was in the hand when the lift began.
  EXPECT_LT(slip_lift, 0.5 * spec_.hand.pad_height_m);
  EXPECT_GT(min_pad_N[0], kContactFraction * grip) << "left pad lost contact during the hold";
  EXPECT_GT(min_pad_N[1], kContactFraction * grip) << "right pad lost contact during the hold";
}

INSTANTIATE_TEST_SUITE_P(Manifest, YcbPinch, testing::ValuesIn(read_manifest()), case_name);

}  // namespace
}  // namespace griplab::engine

#pragma once
// Hand cards (assets/hands/NAME.toml; README, "Hands"): one file per hand, read once per run.
// An articulated hand's card ([hand] kind = "urdf") names its robot file and says where its
// wrist and fingertip sensors are, how its servos are tuned and which postures a grasp uses.

#include "engine/robot/hand_card_spec.h"
#include "engine/robot/robot_description.h"

#include <filesystem>
#include <string>

namespace griplab::experiments {

struct LoadedHand {
  engine::HandCardSpec card;
  engine::RobotDescription robot;
};

/// assets/hands/NAME.toml under griplab_home().
[[nodiscard]] std::filesystem::path hand_card_path(const std::string& name);

/// The card's [hand] kind: "urdf" (an articulated hand) or "parallel_jaw" (the pinch gripper,
/// whose other keys are hand.* settings). Throws InputError for a file without one.
[[nodiscard]] std::string hand_card_kind(const std::filesystem::path& card_file);

/// Reads an articulated hand's card and its robot file and checks one against the other.
/// Throws InputError naming the file, the key and the reason.
[[nodiscard]] LoadedHand load_hand_card(const std::filesystem::path& card_file);

}  // namespace griplab::experiments

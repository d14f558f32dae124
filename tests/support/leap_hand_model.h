#pragma once
// The LEAP Hand's card and robot (assets/hands/leap_hand.toml), loaded once per test binary.

#include "engine/hand_scene.h"
#include "experiments/hand_card.h"

#include <memory>

namespace griplab::test_support {

inline std::shared_ptr<const engine::HandModel> leap_hand_model() {
  static const std::shared_ptr<const engine::HandModel> model = [] {
    experiments::LoadedHand loaded = experiments::load_hand_card(GRIPLAB_SOURCE_DIR "/assets/hands/leap_hand.toml");
    auto m = std::make_shared<engine::HandModel>();
    m->card = std::move(loaded.card);
    m->robot = std::move(loaded.robot);
    return m;
  }();
  return model;
}

}  // namespace griplab::test_support

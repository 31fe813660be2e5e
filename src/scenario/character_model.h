#pragma once
// What the renderer draws as the character: the skinned body (the default) or the capsule
// mannequin (`--body capsules`, the debugging view and the regression baseline's), built once
// for a motion and posed per frame.

#include <memory>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "body/skinned_body.h"
#include "mocap/body_parts.h"
#include "mocap/clip.h"
#include "mocap/forward_kinematics.h"
#include "render/mannequin.h"
#include "render/sequence.h"

namespace mocapnav::scenario {

enum class BodyKind { kSkinned, kCapsules };
bool ParseBodyKind(std::string_view text, BodyKind& kind);

class CharacterModel {
  public:
    // `motion` and `joints` (its joint positions) must outlive the model.
    CharacterModel(const mocap::Clip& motion, const mocap::BodyPartMap& parts,
                   const mocap::JointPositions& joints, BodyKind kind);

    render::CharacterPoseFn PoseFn() const;
    // What is drawn and, for the skinned body, its checks over every frame of the motion
    // (body_checks.h): for render.json.
    nlohmann::json Describe() const;
    // The skinned body, when that is what is drawn.
    const body::SkinnedBody* skinned() const { return body_ ? &*body_ : nullptr; }

  private:
    void PoseBody(int frame, const std::optional<render::Rgb>& behaviour,
                  render::DynamicShapes& out) const;

    const mocap::Clip& motion_;
    const mocap::JointPositions& joints_;
    std::optional<render::Mannequin> mannequin_;
    std::optional<body::SkinnedBody> body_;
    double build_s_ = 0;
};

}  // namespace mocapnav::scenario

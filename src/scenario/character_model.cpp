#include "scenario/character_model.h"

#include <algorithm>

#include "body/body_checks.h"
#include "core/stage.h"

namespace mocapnav::scenario {
namespace {

// The mannequin's colours: left blue, right red, the trunk grey, the head skin; with a
// behaviour, its colour, darker on the left.
render::Rgb PieceColor(const body::BodyPiece& p, const std::optional<render::Rgb>& behaviour) {
    if (p.region == body::Region::kHead) return {0.80f, 0.76f, 0.70f};
    if (behaviour) {
        const render::Rgb& c = *behaviour;
        if (p.side == body::Side::kLeft) return 0.55f * c;
        if (p.side == body::Side::kRight) return c;
        return 0.5f * c + render::Rgb(0.35f, 0.35f, 0.35f);
    }
    if (p.side == body::Side::kLeft) return {0.10f, 0.22f, 0.60f};
    if (p.side == body::Side::kRight) return {0.66f, 0.14f, 0.08f};
    return {0.62f, 0.60f, 0.56f};
}

// The body's checks over every frame of its motion, as render.json's `body` gives them.
nlohmann::json CheckFields(const body::BodyMotionCheck& check) {
    return {{"frames_checked", check.frames},
            {"interpenetration_max_m", check.interpenetration_max_m},
            {"interpenetration_frame", check.interpenetration_frame},
            {"interpenetration_parts", check.interpenetration_parts},
            {"fold_max_m", check.fold_max_m},
            {"fold_frame", check.fold_frame},
            {"fold_parts", check.fold_parts},
            {"volume_deviation_max", check.volume_deviation_max},
            {"lowest_point_m", check.lowest_point_m},
            {"lowest_frame", check.lowest_frame},
            {"lowest_part", check.lowest_part}};
}

}  // namespace

bool ParseBodyKind(std::string_view text, BodyKind& kind) {
    if (text == "skinned") return kind = BodyKind::kSkinned, true;
    if (text == "capsules") return kind = BodyKind::kCapsules, true;
    return false;
}

CharacterModel::CharacterModel(const mocap::Clip& motion, const mocap::BodyPartMap& parts,
                               const mocap::JointPositions& joints, BodyKind kind)
    : motion_(motion), joints_(joints) {
    const core::Stopwatch watch;
    if (kind == BodyKind::kCapsules)
        mannequin_.emplace(*motion.skeleton, parts, motion.unit_to_m);
    else
        body_.emplace(body::SkinnedBody::Of(motion, parts));
    build_s_ = watch.Elapsed();
}

nlohmann::json CharacterModel::Describe() const {
    if (!body_) return {{"kind", "capsules"}};
    const body::BodyMesh& mesh = body_->mesh();
    const body::MeshTopology topology = body::CheckTopology(mesh.triangles);
    const core::Stopwatch watch;
    const body::BodyMotionCheck check = body::CheckBodyMotion(*body_, motion_);
    nlohmann::json out = CheckFields(check);
    out.update({{"kind", "skinned"},
                {"vertices", mesh.vertices.size()},
                {"triangles", mesh.triangles.size()},
                {"build_s", build_s_},
                {"closed_manifold", topology.closed_manifold()},
                {"check_ms_per_frame", 1e3 * watch.Elapsed() / std::max(1, check.frames)}});
    return out;
}

render::CharacterPoseFn CharacterModel::PoseFn() const {
    if (mannequin_) return render::MannequinPose(*mannequin_, joints_);
    return [this](int frame, const std::optional<render::Rgb>& behaviour,
                  render::DynamicShapes& out) { PoseBody(frame, behaviour, out); };
}

void CharacterModel::PoseBody(int frame, const std::optional<render::Rgb>& behaviour,
                              render::DynamicShapes& out) const {
    mocap::JointTransforms joints;
    mocap::ComputeFrameTransforms(*motion_.skeleton, motion_.row(frame), motion_.SceneFromFile(),
                                  joints);
    render::DynamicMesh& mesh = out.meshes.emplace_back();
    body_->Pose(joints, mesh.vertices);
    body_->Normals(mesh.vertices, mesh.normals);
    const body::BodyMesh& bind = body_->mesh();
    mesh.triangles = bind.triangles;
    const auto& pieces = body_->plan().pieces;
    mesh.triangle_colors.resize(bind.triangles.size());
    for (size_t t = 0; t < bind.triangles.size(); ++t)
        mesh.triangle_colors[t] = PieceColor(pieces[static_cast<size_t>(bind.piece[t])], behaviour);
}

}  // namespace mocapnav::scenario

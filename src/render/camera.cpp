#include "render/camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace mocapnav::render {
namespace {

constexpr float kDegToRad = 3.14159265358979f / 180.0f;

// How far back along -forward the eye must sit, looking at `target`, so every corner of
// `box` lies inside the field of view (with a small margin).
float FitDistance(const Camera& cam, const Eigen::Vector3f& target,
                  const Eigen::AlignedBox3f& box) {
    const float th = cam.tan_half_vfov * 0.94f, tw = th * cam.aspect;
    float distance = 0.5f;
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3f p =
            box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(k)) - target;
        const float depth = p.dot(cam.forward);
        distance = std::max(distance, std::abs(p.dot(cam.right)) / tw - depth);
        distance = std::max(distance, std::abs(p.dot(cam.up)) / th - depth);
    }
    return distance;
}

Camera Oriented(const Eigen::Vector3f& forward, const Eigen::Vector3f& up_hint, float vfov_deg,
                float aspect) {
    Camera c;
    c.forward = forward.normalized();
    c.right = c.forward.cross(up_hint).normalized();
    c.up = c.right.cross(c.forward);
    c.tan_half_vfov = std::tan(0.5f * vfov_deg * kDegToRad);
    c.aspect = aspect;
    return c;
}

Camera Framed(const Eigen::Vector3f& forward, const Eigen::Vector3f& up_hint,
              const Eigen::AlignedBox3f& box, float vfov_deg, float aspect) {
    Camera c = Oriented(forward, up_hint, vfov_deg, aspect);
    const Eigen::Vector3f target = box.center();
    c.eye = target - FitDistance(c, target, box) * c.forward;
    return c;
}

// Across the direction of travel, so the motion runs left to right on screen.
Eigen::Vector3f SideForward(const Eigen::Vector2f& travel, float pitch_deg) {
    const Eigen::Vector2f t = travel.normalized();
    const Eigen::Vector2f across(-t.y(), t.x());  // travel rotated +90 deg
    const float p = pitch_deg * kDegToRad;
    return Eigen::Vector3f(across.x() * std::cos(p), across.y() * std::cos(p), -std::sin(p));
}

// A critically damped spring (Kirmse, Game Programming Gems 4, 2004): follows `goal` with
// time constant 1 / omega, without overshoot, whatever the frame rate.
struct DampedValue {
    Eigen::Vector2f x = Eigen::Vector2f::Zero(), v = Eigen::Vector2f::Zero();
    void Step(const Eigen::Vector2f& goal, float omega, float dt) {
        const float k = omega * dt;
        const float decay = 1 / (1 + k + 0.48f * k * k + 0.235f * k * k * k);
        const Eigen::Vector2f change = x - goal;
        const Eigen::Vector2f temp = (v + omega * change) * dt;
        v = (v - omega * temp) * decay;
        x = goal + (change + temp) * decay;
    }
};

// The demo camera looking along heading `h` at `aim`, `reach` metres either side in view: from
// behind and to the side (the three-quarter view's diagonal), 22 degrees down.
Camera PlaceDemoCamera(const Framing& f, float aspect, const Eigen::Vector2f& h,
                       const Eigen::Vector2f& aim, float reach) {
    const Eigen::Vector3f side = SideForward(h, 0);
    const Eigen::Vector2f diagonal = (Eigen::Vector2f(side.x(), side.y()) + 1.1f * h).normalized();
    const float pitch = 22 * kDegToRad;
    const Eigen::Vector3f forward(diagonal.x() * std::cos(pitch), diagonal.y() * std::cos(pitch),
                                  -std::sin(pitch));
    Camera c = Oriented(forward, Eigen::Vector3f::UnitZ(), f.vfov_deg, aspect);
    const float height = std::max(1.8f, f.bounds.max().z());
    const Eigen::Vector3f centre(aim.x(), aim.y(), 0.45f * height);
    const Eigen::AlignedBox3f window(centre - Eigen::Vector3f(reach, reach, 0.45f * height),
                                     centre + Eigen::Vector3f(reach, reach, 0.55f * height));
    c.eye = centre - FitDistance(c, centre, window) * c.forward;
    return c;
}

// Where, within the next 1.5 s from frame k, the character comes within 0.6 m of an
// obstacle: the point on its path, and the obstacle's top (at most 2.5 m). None when it
// meets none.
bool NextMeeting(const Framing& f, int k, Eigen::Vector2f& at, float& top) {
    const int n = static_cast<int>(f.trajectory.size());
    const int ahead = static_cast<int>(std::lround(1.5f * f.fps));
    for (int q = k; q <= std::min(n - 1, k + ahead); ++q) {
        const Eigen::Vector2f p = f.trajectory[static_cast<size_t>(q)].head<2>();
        for (const Eigen::AlignedBox3f& box : f.obstacles) {
            const Eigen::AlignedBox2f flat(box.min().head<2>(), box.max().head<2>());
            if (flat.exteriorDistance(p) > 0.6f) continue;
            at = p;
            top = std::clamp(box.max().z(), 0.0f, 2.5f);
            return true;
        }
    }
    return false;
}

bool InView(const Camera& c, const Eigen::Vector3f& p) {
    Eigen::Vector2f s;
    return c.Project(p, s) && s.minCoeff() >= 0.05f && s.maxCoeff() <= 0.95f;
}

// How far around its aim the demo camera shows at frame k: the body and a step either side,
// as close as keeps the character above a third of the image height; wider only as far as
// the next obstacle's meeting point (on the floor and at the obstacle's top) needs to come
// into view, so the approach, the clearance and the exit stay in view.
float DemoReach(const Framing& f, float aspect, const Eigen::Vector2f& h,
                const Eigen::Vector2f& aim, int k) {
    constexpr float kBody = 0.9f;  // metres either side of the aim, the character alone
    Eigen::Vector2f at;
    float top = 0, reach = kBody;
    if (!NextMeeting(f, k, at, top)) return kBody;
    for (int step = 0; step < 12; ++step, reach *= 1.12f) {
        const Camera c = PlaceDemoCamera(f, aspect, h, aim, reach);
        if (InView(c, {at.x(), at.y(), 0}) && InView(c, {at.x(), at.y(), top})) break;
    }
    return reach;
}

Camera DemoCamera(const Framing& f, float aspect, int frame) {
    const int n = static_cast<int>(f.trajectory.size());
    const Eigen::Vector2f travel =
        f.travel.norm() > 1e-6f ? f.travel.normalized() : Eigen::Vector2f(1, 0);
    if (n == 0)
        return Framed(SideForward(travel, 18), Eigen::Vector3f::UnitZ(), f.bounds, f.vfov_deg,
                      aspect);
    const int second = static_cast<int>(std::lround(f.fps));  // aim 1 s ahead, heading over 2 s
    auto at = [&](int k) { return f.trajectory[static_cast<size_t>(std::clamp(k, 0, n - 1))]; };
    auto aim = [&](int k) -> Eigen::Vector2f {
        return (0.75f * at(k) + 0.25f * at(k + second)).head<2>();
    };
    Eigen::Vector2f heading = travel;
    auto heading_goal = [&](int k) {
        const Eigen::Vector2f d = (at(k + second) - at(k - second)).head<2>();
        if (d.norm() > 0.2f) heading = d.normalized();  // standing still keeps the last one
        return heading;
    };
    // Replayed from the first frame, so any frame is rendered the same on its own. The reach
    // widens and narrows through the same kind of spring: the camera pulls back and closes
    // in smoothly, never cuts.
    DampedValue target{aim(0)}, dir{heading_goal(0)};
    DampedValue reach{Eigen::Vector2f::Constant(DemoReach(f, aspect, dir.x, aim(0), 0))};
    auto facing = [&] { return dir.x.norm() > 1e-6f ? dir.x.normalized().eval() : travel; };
    const float dt = 1 / f.fps;
    for (int k = 1; k <= std::clamp(frame, 0, n - 1); ++k) {
        target.Step(aim(k), 2.5f, dt);        // about 0.4 s behind its goal
        dir.Step(heading_goal(k), 1.2f, dt);  // turns take about a second to follow
        reach.Step(Eigen::Vector2f::Constant(DemoReach(f, aspect, facing(), target.x, k)), 1.5f,
                   dt);
    }
    return PlaceDemoCamera(f, aspect, facing(), target.x, reach.x.x());
}

}  // namespace

Eigen::Vector3f Camera::Direction(float sx, float sy) const {
    const float x = (2 * sx - 1) * tan_half_vfov * aspect;
    const float y = (1 - 2 * sy) * tan_half_vfov;
    return (forward + x * right + y * up).normalized();
}

bool Camera::Project(const Eigen::Vector3f& p, Eigen::Vector2f& image) const {
    const Eigen::Vector3f d = p - eye;
    const float z = d.dot(forward);
    if (z <= 1e-6f) return false;
    const float x = d.dot(right) / (z * tan_half_vfov * aspect);
    const float y = d.dot(up) / (z * tan_half_vfov);
    image = {0.5f * (x + 1), 0.5f * (1 - y)};
    return true;
}

Camera LookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, float vfov_deg,
              float aspect, const Eigen::Vector3f& up_hint) {
    Camera c = Oriented(target - eye, up_hint, vfov_deg, aspect);
    c.eye = eye;
    return c;
}

std::string_view CameraKindName(CameraKind kind) {
    switch (kind) {
        case CameraKind::kSide:
            return "side";
        case CameraKind::kFollow:
            return "follow";
        case CameraKind::kTop:
            return "top";
        case CameraKind::kThreeQuarter:
            return "three-quarter";
        case CameraKind::kDemo:
            return "demo";
    }
    return "?";
}

bool ParseCameraKind(std::string_view name, CameraKind& kind) {
    for (CameraKind k : {CameraKind::kSide, CameraKind::kFollow, CameraKind::kTop,
                         CameraKind::kThreeQuarter, CameraKind::kDemo}) {
        if (CameraKindName(k) == name) {
            kind = k;
            return true;
        }
    }
    return false;
}

Camera FrameCamera(CameraKind kind, const Framing& f, float aspect, int frame) {
    const Eigen::Vector2f t =
        f.travel.norm() > 1e-6f ? f.travel.normalized() : Eigen::Vector2f(1, 0);
    switch (kind) {
        case CameraKind::kSide:
            return Framed(SideForward(t, 18), Eigen::Vector3f::UnitZ(), f.bounds, f.vfov_deg,
                          aspect);
        case CameraKind::kTop: {
            // Looking straight down with the travel direction to the right of the image.
            const Eigen::Vector3f up_hint(-t.y(), t.x(), 0);
            return Framed(-Eigen::Vector3f::UnitZ(), up_hint, f.bounds, f.vfov_deg, aspect);
        }
        case CameraKind::kThreeQuarter: {
            const Eigen::Vector3f side = SideForward(t, 0);
            const Eigen::Vector3f diagonal = side + 0.8f * Eigen::Vector3f(t.x(), t.y(), 0);
            const Eigen::Vector2f h(diagonal.x(), diagonal.y());
            const float p = 32 * kDegToRad;
            const Eigen::Vector3f forward(h.normalized().x() * std::cos(p),
                                          h.normalized().y() * std::cos(p), -std::sin(p));
            return Framed(forward, Eigen::Vector3f::UnitZ(), f.bounds, f.vfov_deg, aspect);
        }
        case CameraKind::kDemo:
            return DemoCamera(f, aspect, frame);
        case CameraKind::kFollow: {
            // The root smoothed over about a second, so the camera glides instead of bobbing
            // with every step; the window keeps 2 m either side and the whole body in view.
            Eigen::Vector3f target = f.bounds.center();
            if (!f.trajectory.empty()) {
                const int n = static_cast<int>(f.trajectory.size());
                const int c = std::clamp(frame, 0, n - 1);
                Eigen::Vector3f sum = Eigen::Vector3f::Zero();
                int count = 0;
                for (int k = std::max(0, c - 15); k <= std::min(n - 1, c + 15); ++k, ++count)
                    sum += f.trajectory[static_cast<size_t>(k)];
                target = sum / static_cast<float>(count);
            }
            target.z() = 0.5f * (f.bounds.min().z() + f.bounds.max().z());
            const float height = f.bounds.max().z() - std::min(0.0f, f.bounds.min().z());
            Eigen::AlignedBox3f window(target - Eigen::Vector3f(2, 2, 0.5f * height),
                                       target + Eigen::Vector3f(2, 2, 0.5f * height));
            const Eigen::Vector3f forward = SideForward(t, 10);
            Camera c = Oriented(forward, Eigen::Vector3f::UnitZ(), f.vfov_deg, aspect);
            c.eye = target - FitDistance(c, target, window) * c.forward;
            return c;
        }
    }
    return Framed(SideForward(t, 18), Eigen::Vector3f::UnitZ(), f.bounds, f.vfov_deg, aspect);
}

}  // namespace mocapnav::render

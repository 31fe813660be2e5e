#include "compare/scenario_checks.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mocap/bvh.h"
#include "mocap/clip.h"
#include "mocap/forward_kinematics.h"

namespace mocapnav::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json ReadJson(const fs::path& p) {
    try {
        return json::parse(core::ReadFile(p));
    } catch (const json::exception& e) {
        throw core::InputError({p.string()}, fmt::format("not valid JSON: {}", e.what()));
    }
}

// The (x, y) of every row of a path.csv (columns t, x, y, ...).
std::vector<Eigen::Vector2d> ReadPath(const fs::path& csv) {
    std::istringstream in(core::ReadFile(csv));
    std::vector<Eigen::Vector2d> out;
    std::string line;
    std::getline(in, line);  // header
    for (int number = 2; std::getline(in, line); ++number) {
        if (line.empty()) continue;
        double t = 0, x = 0, y = 0;
        if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &x, &y) != 3)
            throw core::InputError({csv.string(), number}, "expected t,x,y,... numbers");
        out.emplace_back(x, y);
    }
    return out;
}

// The largest distance from a point of either path to the other (Hausdorff, over samples).
double PathDistance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
    const auto one_way = [](const auto& p, const auto& q) {
        double worst = 0;
        for (const auto& u : p) {
            double best = HUGE_VAL;
            for (const auto& v : q) best = std::min(best, (u - v).squaredNorm());
            worst = std::max(worst, best);
        }
        return std::sqrt(worst);
    };
    if (a.empty() || b.empty()) return a.empty() && b.empty() ? 0 : HUGE_VAL;
    return std::max(one_way(a, b), one_way(b, a));
}

mocap::JointPositions Motion(const fs::path& dir) {
    const json motion = ReadJson(dir / "motion.json");
    const double unit = motion.value("bvh_unit_to_m", 0.0);
    if (!(unit > 0))
        throw core::InputError({(dir / "motion.json").string()}, "bvh_unit_to_m is missing");
    return mocap::ComputeJointPositions(
        mocap::ClipFromDocument(mocap::ReadBvhFile(dir / "motion.bvh"), "motion", unit));
}

Check MotionCheck(const fs::path& a, const fs::path& b, const Tolerances& t) {
    Check c;
    c.name = "motion.joint_mm";
    const mocap::JointPositions ma = Motion(a), mb = Motion(b);
    if (ma.num_frames() != mb.num_frames() || ma.num_joints() != mb.num_joints()) {
        c.status = "fail";
        c.message = fmt::format("{} frames of {} joints against {} of {}", mb.num_frames(),
                                mb.num_joints(), ma.num_frames(), ma.num_joints());
        return c;
    }
    double worst = 0;
    int at_frame = 0, at_joint = 0;
    for (int f = 0; f < ma.num_frames(); ++f)
        for (int j = 0; j < ma.num_joints(); ++j) {
            const double d = 1e3 * (ma.At(f, j) - mb.At(f, j)).norm();
            if (d > worst) {
                worst = d;
                at_frame = f;
                at_joint = j;
            }
        }
    c.status = t.joint_mm.Judge(worst);
    c.message = fmt::format("largest joint difference {:.2f} mm (frame {}, joint {})", worst,
                            at_frame, at_joint);
    return c;
}

void MetricsChecks(const json& ma, const json& mb, const Tolerances& t, std::vector<Check>& out) {
    const auto labels = [](const json& m) { return m.value("labels", json::array()).dump(); };
    Check seq;
    seq.name = "behaviours";
    if (labels(ma) != labels(mb)) {
        seq.status = "fail";
        seq.message = fmt::format("{} where the baseline has {}", labels(mb), labels(ma));
    } else {
        seq.message = labels(ma);
    }
    out.push_back(seq);
    Check status;
    status.name = "status";
    status.message = mb.value("status", "?");
    if (ma.value("status", "?") != mb.value("status", "?")) {
        status.status = "fail";
        status.message += fmt::format(" where the baseline is {}", ma.value("status", "?"));
    }
    out.push_back(status);
    // value() returns a copy: bound here, as a range-for over a temporary's items() dangles.
    const json qa = ma.value("quality", json::object()), qb = mb.value("quality", json::object());
    for (const auto& [key, va] : qa.items()) {
        if (!va.is_number() || !qb.contains(key) || !qb[key].is_number()) continue;
        const double x = va.get<double>(), y = qb[key].get<double>();
        const double change = std::abs(y - x) / std::max(std::abs(x), 1e-3);
        out.push_back({"quality." + key, t.quality_relative.Judge(change),
                       fmt::format("{:.4g} against {:.4g} ({:+.1f}%)", y, x,
                                   100 * (y - x) / std::max(std::abs(x), 1e-9))});
    }
    const json ta = ma.value("stages_s", json::object()), tb = mb.value("stages_s", json::object());
    for (const auto& [stage, sa] : ta.items()) {
        if (!sa.is_number() || !tb.contains(stage) || !tb[stage].is_number()) continue;
        const double x = sa.get<double>(), y = tb[stage].get<double>();
        // Too short to time reliably; and a stage the baseline did not time at all (0 s)
        // has no ratio to judge.
        if (x < t.timing_floor_s || !(x > 0)) continue;
        const double ratio = y / x;
        // A slower stage is a performance regression to look at, never a wrong result.
        const char* verdict = t.stage_slowdown.Judge(ratio);
        out.push_back({"timing." + stage, std::string(verdict) == "pass" ? "pass" : "warn",
                       fmt::format("{:.3f} s against {:.3f} s ({:.2f}x)", y, x, ratio)});
    }
}

}  // namespace

std::vector<Check> ScenarioChecks(const fs::path& a, const fs::path& b, const Tolerances& t) {
    std::vector<Check> out;
    const auto both = [&](const char* file, const char* check) {
        // A file the candidate lost fails; one the baseline leaves out (a committed baseline
        // kept small, without motion.bvh) is not compared.
        const bool in_a = fs::exists(a / file), in_b = fs::exists(b / file);
        if (in_a && !in_b)
            out.push_back({check, "fail", fmt::format("{} missing in the candidate", file)});
        else if (in_b && !in_a)
            out.push_back(
                {check, "pass", fmt::format("{} not in the baseline: not compared", file)});
        return in_a && in_b;
    };
    if (both("metrics.json", "metrics"))
        MetricsChecks(ReadJson(a / "metrics.json"), ReadJson(b / "metrics.json"), t, out);
    if (both("path.csv", "path_m")) {
        const double d = PathDistance(ReadPath(a / "path.csv"), ReadPath(b / "path.csv"));
        out.push_back(
            {"path_m", t.path_m.Judge(d), fmt::format("paths at most {:.4f} m apart", d)});
    }
    if (both("motion.bvh", "motion.joint_mm")) out.push_back(MotionCheck(a, b, t));
    return out;
}

}  // namespace mocapnav::compare

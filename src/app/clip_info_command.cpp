// mocapnav clip info FILE.bvh [--joint-map FILE.yaml] [--json]: skeleton, frames and units of
// any well-formed BVH file, and either its body-part mapping (each part's joint, how it was
// found, how sure) with the clip's measures, or what could not be mapped and why. It does not
// fail on a skeleton it cannot map, nor on a one-frame rest pose: it shows what it can.

#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "mocap/body_parts.h"
#include "mocap/clip_library.h"
#include "mocap/forward_kinematics.h"
#include "mocap/structural_mapping.h"
#include "motiondb/clip_analysis.h"

namespace mocapnav::app {
namespace {

struct InfoOptions {
    std::string file, joint_map;
    double unit_to_m = 0;
    bool json = false;
};

struct Info {
    mocap::ManifestEntry entry;
    mocap::Clip clip;
    mocap::MappingAttempt mapping;
    std::optional<motiondb::ClipAnalysis> analysis;  // mapped clips of 2 or more frames
};

Info Gather(const InfoOptions& o) {
    Info in;
    in.clip = mocap::LoadClipAnywhere(o.file, o.unit_to_m, &in.entry, 1);
    const mocap::JointPositions fk = mocap::ComputeJointPositions(in.clip);
    const std::vector<Eigen::Vector3d> pose = motiondb::FirstFramePose(fk);
    in.mapping = mocap::TryMapBodyParts(*in.clip.skeleton, mocap::BuiltinDialects(), &pose);
    if (!o.joint_map.empty()) {
        if (!in.mapping.map) {
            // A joint map may complete a mapping the skeleton alone does not give: start
            // from nothing and require every part.
            mocap::BodyPartMap m;
            m.dialect = "joint map";
            m.joint.fill(-1);
            mocap::ApplyJointMap(*in.clip.skeleton, o.joint_map, m);
            bool complete = true;
            for (int j : m.joint) complete &= j >= 0;
            if (complete) {
                in.mapping.map = m;
                in.mapping.failure.clear();
            } else {
                in.mapping.failure += "; the joint map does not name every part";
            }
        } else {
            mocap::ApplyJointMap(*in.clip.skeleton, o.joint_map, *in.mapping.map);
        }
    }
    if (in.mapping.map && in.clip.num_frames() >= 2)
        in.analysis = motiondb::AnalyseClip(
            in.clip, o.file, motiondb::ObservedPointModel::PaperDefaults(), &*in.mapping.map);
    return in;
}

nlohmann::json ToJson(const InfoOptions& o, const Info& in) {
    const auto& s = *in.clip.skeleton;
    nlohmann::json j = {{"file", o.file},
                        {"label", in.entry.label},
                        {"joints", s.num_real_joints()},
                        {"end_sites", s.num_joints() - s.num_real_joints()},
                        {"channels", s.num_channels()},
                        {"frames", in.clip.num_frames()},
                        {"skipped_frames", in.entry.skip_frames},
                        {"frame_time_s", in.clip.frame_time_s},
                        {"fps", in.clip.fps()},
                        {"duration_s", in.clip.duration_s()},
                        {"unit_to_m", in.clip.unit_to_m},
                        {"unit_source", in.entry.unit_source}};
    if (!in.mapping.map) {
        j["mapping_error"] = in.mapping.failure;
        return j;
    }
    const mocap::BodyPartMap& m = *in.mapping.map;
    j["dialect"] = m.dialect;
    j["mapping"] = nlohmann::json::array();
    for (int p = 0; p < mocap::kBodyPartCount; ++p) {
        const auto& match = m.match[static_cast<size_t>(p)];
        j["mapping"].push_back({{"part", mocap::BodyPartName(static_cast<mocap::BodyPart>(p))},
                                {"joint", s.name(m.joint[static_cast<size_t>(p)])},
                                {"confidence", match.confidence},
                                {"how", match.how}});
    }
    const mocap::RestGeometry g = mocap::MeasureRestPose(s, m);
    j["rest_stature_m"] = g.stature * in.clip.unit_to_m;
    j["rest_leg_length_m"] = g.leg_length * in.clip.unit_to_m;
    if (in.analysis) {
        const auto& st = in.analysis->stats;
        j["height_range_m"] = {st.min_height_m, st.max_height_m};
        j["stature_m"] = st.stature_m;
        j["pelvis_height_median_m"] = st.pelvis_height_median_m;
        j["head_min_m"] = st.head_min_m;
        j["mean_ground_speed_mps"] = st.mean_ground_speed_mps;
        j["net_turn_deg"] = st.net_turn_deg;
    }
    return j;
}

void Print(const nlohmann::json& j) {
    std::printf("%s", fmt::format("file          {}\nlabel         {}\njoints        {} (+{} End "
                                  "Sites), {} channels\nframes        {}, frame time {:.6f} s "
                                  "({:.1f} fps), duration {:.2f} s\nunit          {} m per file "
                                  "unit ({})\n",
                                  j["file"].get<std::string>(), j["label"].get<std::string>(),
                                  j["joints"].get<int>(), j["end_sites"].get<int>(),
                                  j["channels"].get<int>(), j["frames"].get<int>(),
                                  j["frame_time_s"].get<double>(), j["fps"].get<double>(),
                                  j["duration_s"].get<double>(), j["unit_to_m"].get<double>(),
                                  j["unit_source"].get<std::string>())
                          .c_str());
    if (j.contains("mapping_error")) {
        std::printf("mapping       none: %s\n", j["mapping_error"].get<std::string>().c_str());
        return;
    }
    std::printf("mapping       %s\n", j["dialect"].get<std::string>().c_str());
    for (const auto& m : j["mapping"])
        std::printf("  %-11s %-24s %.2f  %s\n", m["part"].get<std::string>().c_str(),
                    m["joint"].get<std::string>().c_str(), m["confidence"].get<double>(),
                    m["how"].get<std::string>().c_str());
    std::printf("rest pose     stature %.3f m, leg (hip to ankle) %.3f m\n",
                j["rest_stature_m"].get<double>(), j["rest_leg_length_m"].get<double>());
    if (!j.contains("stature_m")) return;
    std::printf(
        "%s\n",
        fmt::format("height range  {:.3f} .. {:.3f} m above the floor\nstature       "
                    "{:.3f} m (median head top above the floor)\npelvis height {:.3f} m "
                    "median; head lowest {:.3f} m\nground speed  {:.2f} m/s mean; net "
                    "turn {:+.0f} deg (left positive)",
                    j["height_range_m"][0].get<double>(), j["height_range_m"][1].get<double>(),
                    j["stature_m"].get<double>(), j["pelvis_height_median_m"].get<double>(),
                    j["head_min_m"].get<double>(), j["mean_ground_speed_mps"].get<double>(),
                    j["net_turn_deg"].get<double>())
            .c_str());
}

}  // namespace

void AddClipInfoCommand(CLI::App& clip) {
    static InfoOptions o;
    auto* info = clip.add_subcommand(
        "info", "skeleton, frames, units, body-part mapping and measures of one BVH file");
    info->add_option("file", o.file, "BVH file")->required()->check(CLI::ExistingFile);
    info->add_option("--unit-to-m", o.unit_to_m,
                     "metres per file unit (default: manifest, else from the skeleton)");
    info->add_option("--joint-map", o.joint_map,
                     "YAML {body part: joint name} overriding the mapping")
        ->check(CLI::ExistingFile);
    info->add_flag("--json", o.json, "print JSON");
    info->callback([] {
        const nlohmann::json j = ToJson(o, Gather(o));
        if (o.json)
            std::printf("%s\n", j.dump(2).c_str());
        else
            Print(j);
    });
}

}  // namespace mocapnav::app

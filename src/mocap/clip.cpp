#include "mocap/clip.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/convention.h"
#include "core/error.h"

namespace mocapnav::mocap {

Eigen::Affine3d Clip::SceneFromFile() const {
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.linear() = (up_axis == 2 ? Eigen::Matrix3d::Identity() : core::SceneFromYUp()) * unit_to_m;
    return t;
}

Clip Clip::Slice(int first, int count) const {
    MOCAPNAV_CHECK(first >= 0 && count >= 0 && first + count <= num_frames(), "slice out of range");
    Clip out = *this;
    const auto c = static_cast<size_t>(num_channels());
    out.values.assign(values.begin() + static_cast<long>(static_cast<size_t>(first) * c),
                      values.begin() + static_cast<long>(static_cast<size_t>(first + count) * c));
    return out;
}

Clip Clip::WithoutFrames(const std::vector<int>& frames) const {
    std::vector<int> keep;
    for (int f = 0; f < num_frames(); ++f) {
        if (std::find(frames.begin(), frames.end(), f) == frames.end()) keep.push_back(f);
    }
    Clip out = *this;
    const auto c = static_cast<size_t>(num_channels());
    out.values.resize(keep.size() * c);
    for (size_t i = 0; i < keep.size(); ++i)
        std::copy_n(row(keep[i]), c, out.values.data() + i * c);
    return out;
}

BvhDocument Clip::ToDocument() const {
    BvhDocument doc;
    doc.source = name;
    doc.root = skeleton->ToRaw();
    doc.num_channels = skeleton->num_channels();
    doc.num_frames = num_frames();
    doc.frame_time_s = frame_time_s;
    doc.motion.assign(values.begin(), values.end());
    return doc;
}

std::string Clip::ToString() const {
    return fmt::format("Clip('{}', {} frames at {:.2f} fps, {:.2f} s, unit {} m, {})", name,
                       num_frames(), fps(), duration_s(), unit_to_m,
                       skeleton ? skeleton->ToString() : "no skeleton");
}

Clip ClipFromDocument(BvhDocument&& doc, std::string name, double unit_to_m) {
    Clip clip;
    clip.name = std::move(name);
    clip.skeleton = std::make_shared<const Skeleton>(Skeleton::FromRaw(doc.root));
    clip.frame_time_s = doc.frame_time_s;
    clip.unit_to_m = unit_to_m;
    clip.values = std::move(doc.motion);
    return clip;
}

Clip ClipFromDocument(const BvhDocument& doc, std::string name, double unit_to_m) {
    BvhDocument copy = doc;
    return ClipFromDocument(std::move(copy), std::move(name), unit_to_m);
}

}  // namespace mocapnav::mocap

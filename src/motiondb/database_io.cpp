// The motion database file, version 1:
//   "MNAVMDB\0"  magic (8 bytes)
//   u32          format version
//   u64          length of the JSON header, then the header (config, examples, sizes)
//   f64[]        mean (d), axes (d x k, column-major), eigenvalues, height vectors (N x d)
//   u64          FNV-1a checksum of every byte before it
// Little-endian, as written by x86-64 and aarch64.

#include <cstring>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/rng.h"
#include "motiondb/motion_database.h"

namespace mocapnav::motiondb {
namespace {

constexpr char kMagic[8] = {'M', 'N', 'A', 'V', 'M', 'D', 'B', '\0'};

template <typename T>
void Put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

void PutDoubles(std::string& out, const double* p, size_t n) {
    out.append(reinterpret_cast<const char*>(p), n * 8);
}

class Reader {
  public:
    Reader(const std::string& bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}
    template <typename T>
    T Get(const char* what) {
        T v{};
        Need(sizeof(T), what);
        std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    std::string Text(size_t n, const char* what) {
        Need(n, what);
        std::string s = bytes_.substr(pos_, n);
        pos_ += n;
        return s;
    }
    void Doubles(double* out, size_t n, const char* what) {
        Need(n * 8, what);
        std::memcpy(out, bytes_.data() + pos_, n * 8);
        pos_ += n * 8;
    }
    size_t pos() const { return pos_; }
    [[noreturn]] void Fail(const std::string& what) const { throw core::InputError({file_}, what); }

  private:
    void Need(size_t n, const char* what) const {
        if (n > bytes_.size() || pos_ > bytes_.size() - n) {
            Fail(fmt::format(
                "truncated motion database: the file ends inside the {} (at byte {} of {})", what,
                pos_, bytes_.size()));
        }
    }
    const std::string& bytes_;
    std::string file_;
    size_t pos_ = 0;
};

std::uint64_t Checksum(const char* p, size_t n) { return core::HashString(std::string_view(p, n)); }

nlohmann::json ExampleJson(const MotionExample& e) {
    return {{"label", e.label},
            {"clip", e.clip},
            {"collection", e.collection},
            {"first", e.window.first},
            {"last", e.window.last},
            {"peak", e.window.peak},
            {"fps", e.fps},
            {"speed_mps", e.params.speed_mps},
            {"turn_rate_dps", e.params.turn_rate_dps},
            {"jump_height_pelvis_m", e.params.jump_height_pelvis_m},
            {"jump_height_feet_m", e.params.jump_height_feet_m},
            {"bend_depth_m", e.params.bend_depth_m},
            {"duration_s", e.params.duration_s}};
}

MotionExample ExampleFromJson(const nlohmann::json& j) {
    MotionExample e;
    e.label = j.at("label");
    e.clip = j.at("clip");
    e.collection = j.at("collection");
    e.window = {j.at("first").get<int>(), j.at("last").get<int>(), j.at("peak").get<int>()};
    e.fps = j.at("fps");
    e.params.speed_mps = j.at("speed_mps");
    e.params.turn_rate_dps = j.at("turn_rate_dps");
    e.params.jump_height_pelvis_m = j.at("jump_height_pelvis_m");
    e.params.jump_height_feet_m = j.at("jump_height_feet_m");
    e.params.bend_depth_m = j.at("bend_depth_m");
    e.params.duration_s = j.at("duration_s");
    return e;
}

}  // namespace

void MotionDatabase::Save(const std::filesystem::path& path) const {
    const auto d = static_cast<size_t>(pca_.dimension());
    const auto k = static_cast<size_t>(pca_.components());
    nlohmann::json header = {{"config", config_.ToJson()},
                             {"data", data_},
                             {"dimension", d},
                             {"components", k},
                             {"eigenvalues", pca_.eigenvalues.size()},
                             {"reject_distance", reject_distance_},
                             {"examples", nlohmann::json::array()}};
    for (const MotionExample& e : examples_) header["examples"].push_back(ExampleJson(e));
    const std::string text = header.dump();
    std::string out(kMagic, sizeof(kMagic));
    Put(out, kFileVersion);
    Put(out, static_cast<std::uint64_t>(text.size()));
    out += text;
    PutDoubles(out, pca_.mean.data(), d);
    PutDoubles(out, pca_.axes.data(), d * k);
    PutDoubles(out, pca_.eigenvalues.data(), static_cast<size_t>(pca_.eigenvalues.size()));
    for (const MotionExample& e : examples_) PutDoubles(out, e.height_vector.data(), d);
    Put(out, Checksum(out.data(), out.size()));
    core::WriteFileAtomic(path, out);
}

MotionDatabase MotionDatabase::Load(const std::filesystem::path& path) {
    const std::string bytes = core::ReadFile(path);
    Reader r(bytes, path.string());
    if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
        r.Fail(
            "not a mocapnav motion database (no MNAVMDB tag at the start); build one with "
            "'mocapnav db build'");
    }
    r.Text(sizeof(kMagic), "tag");
    const auto version = r.Get<std::uint32_t>("version");
    if (version != kFileVersion) {
        r.Fail(fmt::format(
            "motion database format version {}, this mocapnav reads version {}: rebuild it with "
            "'mocapnav db build'",
            version, kFileVersion));
    }
    if (bytes.size() < 8) r.Fail("truncated motion database");
    std::uint64_t stored = 0;
    std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
    const auto header_len = r.Get<std::uint64_t>("header length");
    const std::string text = r.Text(static_cast<size_t>(header_len), "header");
    MotionDatabase db;
    try {
        const nlohmann::json h = nlohmann::json::parse(text);
        db.config_ = DatabaseConfig::FromJson(h.at("config"));
        db.data_ = h.at("data");
        db.reject_distance_ = h.at("reject_distance");
        const auto d = h.at("dimension").get<size_t>();
        const auto k = h.at("components").get<size_t>();
        const auto e = h.at("eigenvalues").get<size_t>();
        db.pca_.mean.resize(static_cast<Eigen::Index>(d));
        db.pca_.axes.resize(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(k));
        db.pca_.eigenvalues.resize(static_cast<Eigen::Index>(e));
        r.Doubles(db.pca_.mean.data(), d, "mean");
        r.Doubles(db.pca_.axes.data(), d * k, "principal axes");
        r.Doubles(db.pca_.eigenvalues.data(), e, "eigenvalues");
        for (const auto& ej : h.at("examples")) {
            MotionExample ex = ExampleFromJson(ej);
            ex.height_vector.resize(static_cast<Eigen::Index>(d));
            r.Doubles(ex.height_vector.data(), d, "height vectors");
            db.examples_.push_back(std::move(ex));
        }
    } catch (const nlohmann::json::exception& e) {
        r.Fail(fmt::format("corrupt motion database header: {}", e.what()));
    }
    if (r.pos() + 8 != bytes.size()) {
        r.Fail(fmt::format("corrupt motion database: {} bytes of data where {} were expected",
                           bytes.size(), r.pos() + 8));
    }
    if (Checksum(bytes.data(), bytes.size() - 8) != stored)
        r.Fail("corrupt motion database: checksum mismatch");
    db.Finish();
    return db;
}

}  // namespace mocapnav::motiondb

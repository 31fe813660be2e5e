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
#include "core/byte_reader.h"
#include "core/error.h"
#include "core/json_number.h"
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

MotionExample ExampleFromJson(const nlohmann::json& j, const core::SourceLocation& where) {
    MotionExample e;
    e.label = j.at("label");
    e.clip = j.at("clip");
    e.collection = j.at("collection");
    const auto frame = [&](const char* key, int lo) {
        return core::JsonInteger<int>(j.at(key), {lo}, where, fmt::format("an example's {}", key));
    };
    e.window = {frame("first", 0), frame("last", 0), frame("peak", -1)};  // peak -1: none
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

namespace {

// The header's sizes, checked against each other and against the bytes left before any
// buffer is sized from them.
struct Sizes {
    size_t d = 0, k = 0, e = 0, n = 0;
};

Sizes ReadSizes(const nlohmann::json& h, const DatabaseConfig& config, core::ByteReader& r,
                size_t header_at, const core::SourceLocation& where) {
    const auto size = [&](const char* key) {
        return core::JsonInteger<size_t>(h.at(key), {0}, where, fmt::format("header {}", key));
    };
    Sizes z{size("dimension"), size("components"), size("eigenvalues"), h.at("examples").size()};
    const auto expected_d = static_cast<size_t>(config.vector.m) * kNumPoints;
    if (z.d != expected_d)
        r.Fail(header_at, fmt::format("header dimension {}: the config's m = {} gives {}", z.d,
                                      config.vector.m, expected_d));
    if (z.k < 1 || z.k > z.d || z.k > z.e)
        r.Fail(header_at, fmt::format("header components {}: expected 1 to {} (eigenvalues {})",
                                      z.k, std::min(z.d, z.e), z.e));
    // Every array is 8-byte doubles, then the 8-byte checksum.
    r.ExpectRoom(z.d, 8, 8, header_at, "dimension");
    r.ExpectRoom(z.k, 8 * z.d, 8 + 8 * z.d, header_at, "components");
    r.ExpectRoom(z.e, 8, 8 + 8 * z.d * (1 + z.k), header_at, "eigenvalues");
    r.ExpectRoom(z.n, 8 * z.d, 8 + 8 * (z.d * (1 + z.k) + z.e), header_at, "examples");
    return z;
}

}  // namespace

MotionDatabase MotionDatabase::Load(const std::filesystem::path& path) {
    const std::string bytes = core::ReadFile(path);
    core::ByteReader r(bytes, path.string());
    r.ExpectHeader(kMagic, kFileVersion, "mocapnav motion database");
    const size_t length_at = r.pos();
    const auto header_len = r.Get<std::uint64_t>("header length");
    r.ExpectRoom(header_len, 1, 8, length_at, "header length");
    const size_t header_at = r.pos();
    const std::string_view text = r.Bytes(static_cast<size_t>(header_len), "header");
    MotionDatabase db;
    Sizes z;
    try {
        const nlohmann::json h = nlohmann::json::parse(text);
        db.config_ = DatabaseConfig::FromJson(h.at("config"), path.string());
        db.data_ = h.at("data");
        db.reject_distance_ = h.at("reject_distance");
        const core::SourceLocation where{fmt::format("{}: byte {}", path.string(), header_at)};
        z = ReadSizes(h, db.config_, r, header_at, where);
        for (const auto& ej : h.at("examples")) db.examples_.push_back(ExampleFromJson(ej, where));
    } catch (const nlohmann::json::exception& e) {
        r.Fail(header_at, fmt::format("corrupt motion database header: {}", e.what()));
    }
    const size_t expected = r.pos() + 8 * (z.d * (1 + z.k) + z.e + z.n * z.d) + 8;
    if (expected != bytes.size())
        r.Fail(header_at,
               fmt::format("the header promises a file of {} bytes, it has {}{}", expected,
                           bytes.size(), bytes.size() < expected ? " (cut short)" : ""));
    r.ExpectChecksum(core::HashString);
    const auto rows = [](size_t n) { return static_cast<Eigen::Index>(n); };
    db.pca_.mean.resize(rows(z.d));
    db.pca_.axes.resize(rows(z.d), rows(z.k));
    db.pca_.eigenvalues.resize(rows(z.e));
    r.Doubles(db.pca_.mean.data(), z.d, "mean");
    r.Doubles(db.pca_.axes.data(), z.d * z.k, "principal axes");
    r.Doubles(db.pca_.eigenvalues.data(), z.e, "eigenvalues");
    for (MotionExample& ex : db.examples_) {
        ex.height_vector.resize(rows(z.d));
        r.Doubles(ex.height_vector.data(), z.d, "height vectors");
        if (!ex.height_vector.allFinite()) r.Fail("a height vector holds NaN or infinity");
    }
    if (!db.pca_.mean.allFinite() || !db.pca_.axes.allFinite() || !db.pca_.eigenvalues.allFinite())
        r.Fail(header_at, "the principal axes hold NaN or infinity");
    db.Finish();
    return db;
}

}  // namespace mocapnav::motiondb

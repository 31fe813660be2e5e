// BVH reader. The hierarchy is parsed token by token with line tracking; the motion table,
// which is nearly all of the bytes, goes through a tight loop with fast_float, and positions
// for messages are recomputed from byte offsets only when something is wrong.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fast_float/fast_float.h>
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/atomic_file.h"
#include "core/checked_number.h"
#include "core/error.h"
#include "core/mapped_file.h"
#include "mocap/bvh.h"

namespace mocapnav::mocap {
namespace {

constexpr int kMaxDepth = 256;
constexpr long long kMaxFrames = 50'000'000;

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool IsSpace(char c) { return IsBlank(c) || c == '\n'; }

// Clinger's fast path for the plain decimals that make up BVH motion ("0", "-21",
// "16.7048"): with at most 15 digits the mantissa is an exact double and dividing by an exact
// power of ten (<= 1e22) is correctly rounded, so the result equals fast_float's. Returns
// null for anything else (exponents, long mantissas, nan/inf), which goes to fast_float.
const char* ParsePlainDecimal(const char* p, const char* end, double& value) {
    static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const bool negative = p < end && *p == '-';
    if (p < end && (*p == '-' || *p == '+')) ++p;
    std::uint64_t mantissa = 0;
    int digits = 0, fraction = 0;
    while (p < end && static_cast<unsigned>(*p - '0') < 10u) {
        mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
        ++p;
        ++digits;
    }
    if (p < end && *p == '.') {
        ++p;
        while (p < end && static_cast<unsigned>(*p - '0') < 10u) {
            mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
            ++p;
            ++digits;
            ++fraction;
        }
    }
    if (digits == 0 || digits > 15 || fraction > 22) return nullptr;
    if (p < end && (*p == 'e' || *p == 'E')) return nullptr;
    double d = static_cast<double>(mantissa);
    if (fraction) d /= kPow10[fraction];
    value = negative ? -d : d;
    return p;
}

class Parser {
  public:
    Parser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

    BvhDocument Run() {
        CheckLooksLikeText();
        BvhDocument doc;
        doc.source = source_;
        ExpectKeyword("HIERARCHY");
        const size_t root_at = NextTokenStart();
        if (Peek() != "ROOT") Fail(root_at, fmt::format("expected ROOT, found '{}'", Peek()));
        Token();
        doc.root = ParseJointBody(LineOf(root_at), /*depth=*/1, /*end_site=*/false);
        doc.num_channels = CountChannels(doc.root);
        ParseMotionHeader(doc);
        ParseMotion(doc);
        return doc;
    }

  private:
    // ---- positions and errors ---------------------------------------------------------
    int LineOf(size_t offset) const {
        return 1 + static_cast<int>(
                       std::count(text_.begin(), text_.begin() + static_cast<long>(offset), '\n'));
    }
    core::SourceLocation Where(size_t offset) const {
        offset = std::min(offset, text_.size());
        size_t line_start = offset == 0 ? std::string_view::npos : text_.rfind('\n', offset - 1);
        line_start = (line_start == std::string_view::npos) ? 0 : line_start + 1;
        return {source_, LineOf(offset), static_cast<int>(offset - line_start) + 1};
    }
    [[noreturn]] void Fail(size_t offset, const std::string& what) const {
        throw core::InputError(Where(offset), what);
    }

    void CheckLooksLikeText() const {
        if (text_.empty()) throw core::InputError({source_, 1, 1}, "empty file: not a BVH file");
        const size_t n = std::min<size_t>(text_.size(), 4096);
        size_t odd = 0;
        for (size_t i = 0; i < n; ++i) {
            const auto c = static_cast<unsigned char>(text_[i]);
            if (c == 0) Fail(i, "binary data (NUL byte): not a BVH text file");
            if (c < 9 || (c > 13 && c < 32)) ++odd;
        }
        if (odd * 20 > n) Fail(0, "binary data: not a BVH text file");
    }

    // ---- tokens ------------------------------------------------------------------------
    void SkipSpace() {
        while (pos_ < text_.size() && IsSpace(text_[pos_])) ++pos_;
    }
    size_t NextTokenStart() {
        SkipSpace();
        return pos_;
    }
    std::string_view Peek() {
        SkipSpace();
        size_t end = pos_;
        while (end < text_.size() && !IsSpace(text_[end])) ++end;
        return text_.substr(pos_, end - pos_);
    }
    std::string_view Token() {
        std::string_view t = Peek();
        pos_ += t.size();
        return t;
    }
    // The rest of the current line, trimmed (joint names may contain spaces).
    std::string_view RestOfLine() {
        while (pos_ < text_.size() && IsBlank(text_[pos_])) ++pos_;
        size_t end = pos_;
        while (end < text_.size() && text_[end] != '\n') ++end;
        std::string_view s = text_.substr(pos_, end - pos_);
        pos_ = end;
        while (!s.empty() && IsBlank(s.back())) s.remove_suffix(1);
        return s;
    }
    void ExpectKeyword(std::string_view keyword) {
        const size_t at = NextTokenStart();
        if (at >= text_.size()) Fail(at, fmt::format("file ends where '{}' was expected", keyword));
        const std::string_view t = Token();
        if (t != keyword) Fail(at, fmt::format("expected '{}', found '{}'", keyword, t));
    }
    double Number(const char* what) {
        const size_t at = NextTokenStart();
        if (at >= text_.size()) Fail(at, fmt::format("file ends where {} was expected", what));
        const std::string_view t = Token();
        double v = 0;
        const auto r = fast_float::from_chars(t.data(), t.data() + t.size(), v);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
            Fail(at, fmt::format("expected {} (a number), found '{}'", what, t));
        }
        if (!std::isfinite(v)) Fail(at, fmt::format("{} is not finite: '{}'", what, t));
        return v;
    }
    long long Integer(const char* what) {
        const size_t at = NextTokenStart();
        if (at >= text_.size()) Fail(at, fmt::format("file ends where {} was expected", what));
        return core::ParseInteger<long long>(Token(), {}, Where(at), what);
    }

    // ---- hierarchy -----------------------------------------------------------------------
    RawJoint ParseJointBody(int line, int depth, bool end_site) {
        if (depth > kMaxDepth) Fail(pos_, fmt::format("joints nested deeper than {}", kMaxDepth));
        RawJoint joint;
        joint.line = line;
        joint.is_end_site = end_site;
        if (!end_site) {
            const size_t name_at = pos_;
            std::string_view name = RestOfLine();
            bool brace_on_line = false;
            if (!name.empty() && name.back() == '{') {
                name.remove_suffix(1);
                while (!name.empty() && IsBlank(name.back())) name.remove_suffix(1);
                brace_on_line = true;
            }
            if (name.empty()) Fail(name_at, "joint has no name");
            joint.name = std::string(name);
            if (!brace_on_line) ExpectKeyword("{");
        } else {
            ExpectKeyword("{");
        }
        ExpectKeyword("OFFSET");
        for (int i = 0; i < 3; ++i) joint.offset[i] = Number("an OFFSET value");
        if (end_site) {
            const size_t at = NextTokenStart();
            if (Peek() != "}")
                Fail(at, fmt::format("expected '}}' to close End Site, found '{}'", Peek()));
            Token();
            return joint;
        }
        if (Peek() == "CHANNELS") {
            Token();
            ParseChannels(joint);
        }
        ParseChildren(joint, depth);
        return joint;
    }

    void ParseChannels(RawJoint& joint) {
        const size_t count_at = NextTokenStart();
        const long long n = Integer("a channel count");
        if (n < 0 || n > 6)
            Fail(count_at, fmt::format("channel count {} is not between 0 and 6", n));
        unsigned seen = 0;
        for (long long i = 0; i < n; ++i) {
            const size_t at = NextTokenStart();
            const std::string_view t = Token();
            Channel c{};
            if (!ParseChannelName(t, c)) Fail(at, fmt::format("unknown channel name '{}'", t));
            const unsigned bit = 1u << static_cast<unsigned>(c);
            if (seen & bit) Fail(at, fmt::format("channel '{}' listed twice", t));
            seen |= bit;
            joint.channels.push_back(c);
        }
    }

    static bool ParseChannelName(std::string_view t, Channel& c) {
        static constexpr std::pair<std::string_view, Channel> kNames[] = {
            {"Xposition", Channel::kXposition}, {"Yposition", Channel::kYposition},
            {"Zposition", Channel::kZposition}, {"Xrotation", Channel::kXrotation},
            {"Yrotation", Channel::kYrotation}, {"Zrotation", Channel::kZrotation}};
        for (const auto& [name, ch] : kNames) {
            if (t.size() == name.size() &&
                std::equal(t.begin(), t.end(), name.begin(), [](char a, char b) {
                    return std::tolower(static_cast<unsigned char>(a)) ==
                           std::tolower(static_cast<unsigned char>(b));
                })) {
                c = ch;
                return true;
            }
        }
        return false;
    }

    void ParseChildren(RawJoint& joint, int depth) {
        while (true) {
            const size_t at = NextTokenStart();
            if (at >= text_.size())
                Fail(at, fmt::format("file ends inside joint '{}' (missing '}}')", joint.name));
            const std::string_view t = Token();
            if (t == "}") return;
            if (t == "JOINT") {
                joint.children.push_back(ParseJointBody(LineOf(at), depth + 1, false));
            } else if (t == "End") {
                const size_t site_at = NextTokenStart();
                if (Token() != "Site") Fail(site_at, "expected 'Site' after 'End'");
                RawJoint site = ParseJointBody(LineOf(at), depth + 1, true);
                site.name = joint.name + "_End";
                joint.children.push_back(std::move(site));
            } else if (t == "MOTION") {
                Fail(at,
                     fmt::format("MOTION before joint '{}' was closed (missing '}}')", joint.name));
            } else {
                Fail(at,
                     fmt::format("unexpected '{}' in joint '{}' (expected JOINT, End Site or '}}')",
                                 t, joint.name));
            }
        }
    }

    // ---- motion --------------------------------------------------------------------------
    void ParseMotionHeader(BvhDocument& doc) {
        ExpectKeyword("MOTION");
        const size_t frames_at = NextTokenStart();
        std::string_view t = Token();
        if (t == "Frames") {  // tolerate "Frames :"
            if (Token() != ":") Fail(frames_at, "expected 'Frames:'");
        } else if (t != "Frames:") {
            Fail(frames_at, fmt::format("expected 'Frames:', found '{}'", t));
        }
        const size_t count_at = NextTokenStart();
        const long long frames = Integer("a frame count");
        if (frames < 0) Fail(count_at, fmt::format("negative frame count {}", frames));
        // Each value needs at least two bytes ("0 "): a larger count cannot be in this file.
        const long long room =
            static_cast<long long>(text_.size()) / (2 * std::max(1, doc.num_channels)) + 1;
        if (frames > kMaxFrames || (doc.num_channels > 0 && frames > room)) {
            Fail(count_at, fmt::format("frame count {} is impossible for a file of {} bytes",
                                       frames, text_.size()));
        }
        doc.num_frames = static_cast<int>(frames);
        ExpectKeyword("Frame");
        const size_t time_at = NextTokenStart();
        t = Token();
        if (t != "Time:") Fail(time_at, fmt::format("expected 'Frame Time:', found 'Frame {}'", t));
        const size_t ft_at = NextTokenStart();
        doc.frame_time_s = Number("the frame time");
        if (!(doc.frame_time_s > 0.0) || doc.frame_time_s > 10.0) {
            Fail(ft_at, fmt::format("frame time {} s is not in (0, 10]", doc.frame_time_s));
        }
        // The first frame starts on the next line.
        while (pos_ < text_.size() && text_[pos_] != '\n') {
            if (!IsBlank(text_[pos_])) Fail(pos_, "unexpected text after the frame time");
            ++pos_;
        }
    }

    // Frame lines are found first (memchr is fast), then parsed in parallel chunks. Each
    // chunk keeps its first error; the one earliest in the file is reported.
    void ParseMotion(BvhDocument& doc) {
        const std::vector<size_t> lines = FrameLineStarts(doc.num_frames);
        if (!lines.empty()) doc.motion_first_line = LineOf(lines[0]);
        doc.motion.resize(static_cast<size_t>(doc.num_frames) *
                          static_cast<size_t>(doc.num_channels));
        struct ChunkError {
            size_t offset = std::string::npos;
            std::string message;
        };
        const size_t chunk = 256;
        const size_t chunks = (lines.size() + chunk - 1) / chunk;
        std::vector<ChunkError> errors(chunks);
        tbb::parallel_for(size_t{0}, chunks, [&](size_t c) {
            for (size_t f = c * chunk; f < std::min(lines.size(), (c + 1) * chunk); ++f) {
                double* row = doc.motion.data() + f * static_cast<size_t>(doc.num_channels);
                if (!ParseFrame(lines[f], static_cast<int>(f), doc.num_channels, row,
                                errors[c].offset, errors[c].message)) {
                    return;
                }
            }
        });
        for (const ChunkError& e : errors) {
            if (e.offset != std::string::npos) Fail(e.offset, e.message);
        }
    }

    // Offsets of the first non-blank character of each frame line (blank lines are allowed).
    std::vector<size_t> FrameLineStarts(int frames) const {
        std::vector<size_t> starts;
        starts.reserve(static_cast<size_t>(frames));
        size_t p = pos_;
        const size_t n = text_.size();
        while (true) {
            while (p < n && IsSpace(text_[p])) ++p;
            if (p >= n) break;
            if (starts.size() == static_cast<size_t>(frames)) {
                Fail(p, fmt::format("text after the last of {} frames (the header's Frames: count "
                                    "is too small?)",
                                    frames));
            }
            starts.push_back(p);
            const void* nl = std::memchr(text_.data() + p, '\n', n - p);
            p = nl ? static_cast<size_t>(static_cast<const char*>(nl) - text_.data()) : n;
        }
        if (starts.size() < static_cast<size_t>(frames)) {
            Fail(n, fmt::format("file ends after {} of {} frames", starts.size(), frames));
        }
        return starts;
    }

    // Parses one frame line into `row`; on error sets offset/message and returns false.
    bool ParseFrame(size_t start, int f, int channels, double* row, size_t& err_offset,
                    std::string& err) const {
        const char* p = text_.data() + start;
        const char* const end = text_.data() + text_.size();
        for (int c = 0; c < channels; ++c) {
            while (p < end && IsBlank(*p)) ++p;
            if (p == end || *p == '\n') {
                err_offset = Offset(p);
                err = fmt::format("frame {} has {} values, expected {}", f, c, channels);
                return false;
            }
            const char* token = p;
            const char* next = ParsePlainDecimal(p, end, row[c]);
            if (next && (next == end || IsSpace(*next))) {
                p = next;
                continue;
            }
            const auto r = fast_float::from_chars(p, end, row[c]);
            if (r.ec != std::errc() || (r.ptr < end && !IsSpace(*r.ptr))) {
                const char* tok_end = token;
                while (tok_end < end && !IsSpace(*tok_end) && tok_end - token < 40) ++tok_end;
                err_offset = Offset(token);
                err = fmt::format("frame {}: '{}' is not a number", f,
                                  std::string_view(token, static_cast<size_t>(tok_end - token)));
                return false;
            }
            if (!std::isfinite(row[c])) {
                err_offset = Offset(token);
                err = fmt::format("frame {}: value is not finite", f);
                return false;
            }
            p = r.ptr;
        }
        while (p < end && IsBlank(*p)) ++p;
        if (p < end && *p != '\n') {
            err_offset = Offset(p);
            err = fmt::format("frame {} has more than {} values", f, channels);
            return false;
        }
        return true;
    }

    size_t Offset(const char* p) const { return static_cast<size_t>(p - text_.data()); }

    std::string_view text_;
    const std::string& source_;
    size_t pos_ = 0;
};

}  // namespace

std::string_view ChannelName(Channel c) {
    static constexpr std::string_view kNames[] = {"Xposition", "Yposition", "Zposition",
                                                  "Xrotation", "Yrotation", "Zrotation"};
    return kNames[static_cast<int>(c)];
}

bool IsRotation(Channel c) { return static_cast<int>(c) >= 3; }

int ChannelAxis(Channel c) { return static_cast<int>(c) % 3; }

int CountChannels(const RawJoint& root) {
    int n = static_cast<int>(root.channels.size());
    for (const RawJoint& child : root.children) n += CountChannels(child);
    return n;
}

BvhDocument ParseBvh(std::string_view text, const std::string& source) {
    return Parser(text, source).Run();
}

BvhDocument ReadBvhFile(const std::filesystem::path& path) {
    const core::MappedFile file(path);
    return ParseBvh(file.text(), path.string());
}

}  // namespace mocapnav::mocap

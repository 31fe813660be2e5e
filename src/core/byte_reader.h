#pragma once
// Reading a binary file of mocapnav's own (the motion database, saved roadmaps) without
// trusting it: every read is bounds-checked, every error names the file and the byte offset,
// and sizes are checked against the bytes that are really there before anything is allocated.
// The formats are little-endian; a file whose version reads right only byte-swapped is
// reported as written on a big-endian machine.

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::core {

class ByteReader {
  public:
    ByteReader(std::string_view bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}

    // Throws InputError "file: byte N: what".
    [[noreturn]] void Fail(size_t offset, const std::string& what) const {
        throw InputError({file_}, fmt::format("byte {}: {}", offset, what));
    }
    [[noreturn]] void Fail(const std::string& what) const { Fail(pos_, what); }

    template <typename T>
    T Get(const char* what) {
        Need(sizeof(T), what);
        T v;
        std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    std::string_view Bytes(size_t n, const char* what) {
        Need(n, what);
        const std::string_view s = bytes_.substr(pos_, n);
        pos_ += n;
        return s;
    }
    void Doubles(double* out, size_t n, const char* what) {
        Need(n * sizeof(double), what);
        std::memcpy(out, bytes_.data() + pos_, n * sizeof(double));
        pos_ += n * sizeof(double);
    }

    // Checks an 8-byte tag at the start, then a u32 version, naming a byte-swapped one.
    void ExpectHeader(const char (&magic)[8], std::uint32_t version, const char* kind) {
        if (bytes_.size() < 8 || std::memcmp(bytes_.data(), magic, 8) != 0)
            Fail(0, fmt::format("not a {} (no {} tag at the start)", kind,
                                std::string_view(magic, strnlen(magic, 8))));
        pos_ = 8;
        const auto v = Get<std::uint32_t>("format version");
        if (v == version) return;
        if (__builtin_bswap32(v) == version)
            Fail(8, fmt::format("{} written on a big-endian machine (version {} byte-swapped); "
                                "this mocapnav reads little-endian files",
                                kind, version));
        Fail(8,
             fmt::format("{} format version {}, this mocapnav reads version {}", kind, v, version));
    }

    // `count` items of `item_bytes` each, checked against what is left before the last
    // `reserve` bytes: a length field can never make the reader allocate more than the file
    // holds.
    void ExpectRoom(std::uint64_t count, std::uint64_t item_bytes, std::uint64_t reserve,
                    size_t field_offset, const char* what) const {
        const std::uint64_t left = Left() >= reserve ? Left() - reserve : 0;
        if (item_bytes != 0 && count > left / item_bytes)
            Fail(field_offset, fmt::format("{} {} would need {} bytes, the file has {} left (cut "
                                           "short, or a damaged count)",
                                           what, count, Product(count, item_bytes), left));
    }

    // The u64 FNV-1a checksum in the last 8 bytes, over everything before it.
    void ExpectChecksum(std::uint64_t (*hash)(std::string_view)) const {
        if (bytes_.size() < 16) Fail(bytes_.size(), "the file is cut short (no checksum)");
        std::uint64_t stored;
        std::memcpy(&stored, bytes_.data() + bytes_.size() - 8, 8);
        if (hash(bytes_.substr(0, bytes_.size() - 8)) != stored)
            Fail(bytes_.size() - 8,
                 fmt::format("checksum mismatch: the {} bytes before it are damaged",
                             bytes_.size() - 8));
    }

    size_t pos() const { return pos_; }
    size_t size() const { return bytes_.size(); }
    size_t Left() const { return bytes_.size() - pos_; }

  private:
    static std::string Product(std::uint64_t a, std::uint64_t b) {
        std::uint64_t p = 0;
        return __builtin_mul_overflow(a, b, &p) ? std::string("more than 2^64")
                                                : fmt::format("{}", p);
    }
    void Need(size_t n, const char* what) const {
        if (n > bytes_.size() || pos_ > bytes_.size() - n)
            Fail(fmt::format("the file is cut short inside the {} ({} bytes needed, {} left)", what,
                             n, Left()));
    }

    std::string_view bytes_;
    std::string file_;
    size_t pos_ = 0;
};

}  // namespace mocapnav::core

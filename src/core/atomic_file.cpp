#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace mocapnav::core {

bool IsFile(const std::filesystem::path& path) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec) && !ec;
}
namespace fs = std::filesystem;

namespace {
fs::path TempNameFor(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    // name.tmp.<pid>.<n>.ext keeps the extension last for writers that dispatch on it.
    std::string name = target.stem().string() + ".tmp." + std::to_string(::getpid()) + "." +
                       std::to_string(counter++) + target.extension().string();
    return target.parent_path() / name;
}

void EnsureParent(const fs::path& path) {
    if (path.has_parent_path()) {
        std::error_code ec;
        fs::create_directories(path.parent_path(), ec);
        if (ec) {
            throw InputError({path.parent_path().string()},
                             "cannot create folder: " + ec.message());
        }
    }
}
}  // namespace

std::string ReadFile(const fs::path& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InputError({path.string()}, "cannot open file for reading");
    std::string data;
    std::fseek(f, 0, SEEK_END);
    const long size = std::ftell(f);
    std::fseek(f, 0, SEEK_SET);
    if (size < 0) {
        std::fclose(f);
        throw InputError({path.string()}, "cannot read file (is it a folder?)");
    }
    data.resize(static_cast<size_t>(size));
    const size_t got = size > 0 ? std::fread(data.data(), 1, data.size(), f) : 0;
    std::fclose(f);
    if (got != data.size()) throw InputError({path.string()}, "short read");
    return data;
}

void WriteFileAtomic(const fs::path& path, std::string_view contents) {
    TempFile temp(path);
    {
        std::ofstream out(temp.path(), std::ios::binary | std::ios::trunc);
        if (!out) throw InputError({temp.path().string()}, "cannot open file for writing");
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.flush();
        if (!out) throw InputError({temp.path().string()}, "write failed (disk full?)");
    }
    temp.Commit();
}

TempFile::TempFile(fs::path target) : target_(std::move(target)) {
    EnsureParent(target_);
    temp_ = TempNameFor(target_);
}

TempFile::~TempFile() {
    if (!committed_) {
        std::error_code ec;
        fs::remove(temp_, ec);
    }
}

void TempFile::Commit() {
    std::error_code ec;
    fs::rename(temp_, target_, ec);
    if (ec)
        throw InputError({target_.string()},
                         "cannot move finished file into place: " + ec.message());
    committed_ = true;
}

}  // namespace mocapnav::core

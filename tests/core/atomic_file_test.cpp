#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_data.h"

namespace mocapnav::core {
namespace {
namespace fs = std::filesystem;

TEST(AtomicFile, WritesWholeFileAndLeavesNoTemporary) {
    const fs::path dir = testing::ScratchDir("atomic_write");
    WriteFileAtomic(dir / "sub" / "a.txt", "hello");
    EXPECT_EQ(ReadFile(dir / "sub" / "a.txt"), "hello");
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir / "sub")) files += e.is_regular_file();
    EXPECT_EQ(files, 1);
}

TEST(AtomicFile, UncommittedTempFileIsRemovedAndTargetKept) {
    const fs::path dir = testing::ScratchDir("atomic_abort");
    WriteFileAtomic(dir / "a.txt", "old");
    fs::path temp;
    {
        TempFile t(dir / "a.txt");
        temp = t.path();
        WriteFileAtomic(temp, "half-written");  // a writer that fails before Commit()
        EXPECT_EQ(temp.extension(), ".txt");
    }
    EXPECT_FALSE(fs::exists(temp));
    EXPECT_EQ(ReadFile(dir / "a.txt"), "old");
}

TEST(AtomicFile, MissingFileIsAnInputErrorNamingIt) {
    try {
        ReadFile("/nonexistent/file.bvh");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/file.bvh"), std::string::npos);
    }
}

}  // namespace
}  // namespace mocapnav::core

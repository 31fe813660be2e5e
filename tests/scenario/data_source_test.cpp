// Which collections a run uses: CMU and ACCAD by default (ACCAD only when its folder is
// found), exactly the named ones with --data, and clear errors for a list without CMU, an
// unknown name or a named folder that is missing. Reports credit each collection.

#include <gtest/gtest.h>

#include "core/error.h"
#include "scenario/data_source.h"
#include "support/test_data.h"

namespace mocapnav::scenario {
namespace {

std::vector<std::string> Names(const DataOptions& d) {
    std::vector<std::string> out;
    for (const auto& [name, dir] : d.Folders()) out.push_back(name);
    return out;
}

std::string ErrorOf(const DataOptions& d) {
    try {
        d.Folders();
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "";
}

TEST(DataSource, TheDefaultIsCmuAndAccadAndCmuAloneIsThePapers) {
    MOCAPNAV_NEED_SHARED_DATA();
    DataOptions d;
    d.mocap = testing::SharedCmuDir().string();
    const bool accad = std::filesystem::exists(testing::SharedCmuDir().parent_path() / "accad");
    EXPECT_EQ(Names(d), accad ? std::vector<std::string>({"cmu", "accad"})
                              : std::vector<std::string>({"cmu"}));
    if (accad) {
        EXPECT_NE(d.Describe().find("Open Motion Project by ACCAD/The Ohio State University"),
                  std::string::npos);
        EXPECT_NE(d.Describe().find("CC BY 3.0"), std::string::npos);
    }
    d.data = "cmu";
    EXPECT_EQ(Names(d), std::vector<std::string>({"cmu"}));
    EXPECT_EQ(d.Describe().find("ACCAD"), std::string::npos);
}

TEST(DataSource, BadListsAndMissingFoldersAreClearErrors) {
    MOCAPNAV_NEED_SHARED_DATA();
    DataOptions d;
    d.mocap = testing::SharedCmuDir().string();
    d.data = "accad";
    EXPECT_NE(ErrorOf(d).find("must include cmu"), std::string::npos);
    d.data = "cmu,mixamo";
    EXPECT_NE(ErrorOf(d).find("'mixamo' is not a collection"), std::string::npos);
    d.data = "cmu,accad";
    d.accad = (testing::ScratchDir("no_accad") / "nothing").string();
    const std::string e = ErrorOf(d);
    EXPECT_NE(e.find("the ACCAD clips were not found: looked at"), std::string::npos) << e;
    EXPECT_NE(e.find("nothing"), std::string::npos) << e;
    EXPECT_NE(e.find("accad.osu.edu"), std::string::npos) << e;
}

}  // namespace
}  // namespace mocapnav::scenario

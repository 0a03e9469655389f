// `lanecast --version`: "lanecast X.Y.Z" first (the generated version header), then this CPU's ISAs.
#include "cli_run.hpp"

#include <lanecast/scene.hpp>
#include <lanecast/version.hpp>

#include <gtest/gtest.h>

namespace {

using lanecast::testing::CliTest;

TEST_F(CliTest, VersionPrintsTheVersionThenTheIsas) {
    const auto r = run("--version");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto lines = CliTest::lines(r.out);
    ASSERT_EQ(lines.size(), 2u) << r.out;
    EXPECT_EQ(lines[0], std::string("lanecast ") + LANECAST_VERSION_STRING);
    std::string isas = "ISAs on this CPU:";
    for (const lanecast::Isa i : lanecast::supported_isas()) isas += std::string(" ") + lanecast::to_string(i);
    EXPECT_EQ(lines[1], isas);
    EXPECT_EQ(std::string(lanecast::version()), LANECAST_VERSION_STRING);
    EXPECT_EQ(std::to_string(LANECAST_VERSION_MAJOR) + "." + std::to_string(LANECAST_VERSION_MINOR) + "." +
                  std::to_string(LANECAST_VERSION_PATCH),
              LANECAST_VERSION_STRING);
    EXPECT_TRUE(dir.entries().empty());
}

}  // namespace

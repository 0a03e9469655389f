// The LANECAST_ISA override of Isa::best: a known value forces the ISA, an unknown one is a
// build error; an explicitly requested ISA ignores it.
#include "random_scene.hpp"

#include <cstdlib>
#include <optional>

namespace lctest {
namespace {

// Sets LANECAST_ISA for the scope of a test and restores the previous value.
class IsaEnv {
public:
    explicit IsaEnv(const char* value) {
        if (const char* old = std::getenv("LANECAST_ISA")) old_ = old;
        setenv("LANECAST_ISA", value, 1);
    }
    ~IsaEnv() {
        if (old_) setenv("LANECAST_ISA", old_->c_str(), 1);
        else unsetenv("LANECAST_ISA");
    }
    IsaEnv(const IsaEnv&) = delete;
    IsaEnv& operator=(const IsaEnv&) = delete;

private:
    std::optional<std::string> old_;
};

lanecast::SceneBuilder one_sphere() { return lanecast::SceneBuilder().add(lanecast::SphereDesc{}); }

TEST(ValidationIsa, UnknownValueIsAnError) {
    const IsaEnv env("avx9000");
    auto scene = one_sphere().build();
    ASSERT_FALSE(scene.has_value());
    EXPECT_NE(scene.error().find("LANECAST_ISA"), std::string::npos) << scene.error();
    EXPECT_NE(scene.error().find("avx9000"), std::string::npos) << scene.error();
    EXPECT_TRUE(one_sphere().isa(lanecast::Isa::sse4_2).build().has_value()) << "an explicit ISA ignores the variable";
}

TEST(ValidationIsa, KnownValueForcesIsa) {
    for (const lanecast::Isa isa : lanecast::supported_isas()) {
        const IsaEnv env(lanecast::to_string(isa));
        auto scene = one_sphere().build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        EXPECT_EQ(scene->isa(), isa);
    }
}

TEST(ValidationIsa, EmptyValueMeansBest) {
    const IsaEnv env("");
    auto scene = one_sphere().build();
    ASSERT_TRUE(scene.has_value()) << scene.error();
    EXPECT_EQ(scene->isa(), lanecast::supported_isas().back());
    EXPECT_NE(scene->isa(), lanecast::Isa::best);
}

// Every ISA is either supported (and then chosen exactly) or refused with a message naming it.
TEST(ValidationIsa, EachIsaIsChosenIfSupportedElseAnError) {
    const auto isas = lanecast::supported_isas();
    ASSERT_FALSE(isas.empty());
    EXPECT_EQ(isas.front(), lanecast::Isa::sse4_2);
    for (const lanecast::Isa isa : {lanecast::Isa::sse4_2, lanecast::Isa::avx2, lanecast::Isa::avx512}) {
        SCOPED_TRACE(lanecast::to_string(isa));
        auto scene = one_sphere().isa(isa).build();
        if (std::find(isas.begin(), isas.end(), isa) != isas.end()) {
            ASSERT_TRUE(scene.has_value()) << scene.error();
            EXPECT_EQ(scene->isa(), isa);
        } else {
            ASSERT_FALSE(scene.has_value());
            EXPECT_NE(scene.error().find(lanecast::to_string(isa)), std::string::npos) << scene.error();
        }
    }
}

}  // namespace
}  // namespace lctest

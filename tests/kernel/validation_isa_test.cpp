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
    EXPECT_TRUE(one_sphere().isa(lanecast::supported_isas().front()).build().has_value()) << "an explicit ISA ignores the variable";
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

// Every ISA is chosen exactly if this build compiled it and this CPU runs it, else refused with
// a message naming it and why.
TEST(ValidationIsa, EachIsaIsChosenIfSupportedElseAnError) {
    const auto isas = lanecast::supported_isas();
    const auto compiled = lanecast::compiled_isas();
    ASSERT_FALSE(isas.empty());
    ASSERT_FALSE(compiled.empty());
    const auto has = [](const std::vector<lanecast::Isa>& v, lanecast::Isa i) { return std::find(v.begin(), v.end(), i) != v.end(); };
    for (const lanecast::Isa isa : {lanecast::Isa::sse4_2, lanecast::Isa::avx2, lanecast::Isa::avx512}) {
        SCOPED_TRACE(lanecast::to_string(isa));
        auto scene = one_sphere().isa(isa).build();
        if (has(isas, isa)) {
            ASSERT_TRUE(has(compiled, isa));
            ASSERT_TRUE(scene.has_value()) << scene.error();
            EXPECT_EQ(scene->isa(), isa);
        } else {
            ASSERT_FALSE(scene.has_value());
            EXPECT_NE(scene.error().find(lanecast::to_string(isa)), std::string::npos) << scene.error();
            const char* why = has(compiled, isa) ? "not supported by this CPU" : "not compiled into this build";
            EXPECT_NE(scene.error().find(why), std::string::npos) << scene.error();
        }
    }
}

// The supported ISAs are the compiled ones this CPU runs, in the same order.
TEST(ValidationIsa, SupportedIsTheCompiledThisCpuRuns) {
    const auto isas = lanecast::supported_isas();
    const auto compiled = lanecast::compiled_isas();
    EXPECT_TRUE(std::includes(compiled.begin(), compiled.end(), isas.begin(), isas.end()));
    EXPECT_TRUE(std::is_sorted(compiled.begin(), compiled.end()));
}

}  // namespace
}  // namespace lctest

// SceneBuilder::build refuses every invalid description with a one-line message naming the
// object index, its kind and the field (docs/design.md §3).
#include "random_scene.hpp"

#include <limits>

namespace lctest {
namespace {

using lanecast::Precisions;
using lanecast::SceneBuilder;
using lanecast::Vec3;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
constexpr float kInff = std::numeric_limits<float>::infinity();

// Three valid objects, then `bad` (so the index in the message is 3), then a valid one.
SceneBuilder with_bad(const ObjectDesc& bad) {
    std::vector<ObjectDesc> objects = {sphere({0, 0, 0}, 1), plane({0, -1, 0}, {0, 1, 0}), sphere({3, 0, 0}, 2), bad,
                                       sphere({0, 5, 0}, 1)};
    return builder_for(objects, all_configs().front());
}

void expect_error(const SceneBuilder& b, const std::string& want, Precisions p = Precisions::both) {
    auto scene = b.build(p);
    ASSERT_FALSE(scene.has_value()) << "expected: " << want;
    EXPECT_NE(scene.error().find(want), std::string::npos) << "got: " << scene.error() << "\nexpected: " << want;
    EXPECT_EQ(scene.error().find('\n'), std::string::npos) << "one line";
}

std::vector<Vec3> bad_vectors() {
    return {{kNaN, 0, 0}, {0, kNaN, 0}, {0, 0, kNaN}, {kInf, 0, 0}, {0, -kInf, 0}, {0, 0, kInf}};
}

TEST(ValidationScene, SphereCentreMustBeFinite) {
    for (const Vec3& c : bad_vectors()) expect_error(with_bad(sphere(c, 1)), "object 3 (sphere): center: must be finite");
}

TEST(ValidationScene, RadiusMustBeFiniteAndPositive) {
    for (const double r : {0.0, -0.0, -1.0, kNaN, kInf, -kInf})
        expect_error(with_bad(sphere({0, 0, 0}, r)), "object 3 (sphere): radius: must be finite and > 0");
}

TEST(ValidationScene, PlanePointMustBeFinite) {
    for (const Vec3& p : bad_vectors()) expect_error(with_bad(plane(p, {0, 1, 0})), "object 3 (plane): point: must be finite");
}

TEST(ValidationScene, NormalMustBeNonZeroAndFinite) {
    std::vector<Vec3> normals = bad_vectors();
    normals.push_back({0, 0, 0});
    normals.push_back({-0.0, 0, -0.0});
    for (const Vec3& n : normals)
        expect_error(with_bad(plane({0, 0, 0}, n)), "object 3 (plane): normal: must be non-zero and finite");
}

TEST(ValidationScene, TinyAndHugeNormalsAreNormalized) {
    for (const double m : {1e-300, 1e300}) {
        auto scene = with_bad(plane({0, 0, 0}, {0, 3 * m, 4 * m})).build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        EXPECT_DOUBLE_EQ(scene->plane(3).normal.y, 0.6);
        EXPECT_DOUBLE_EQ(scene->plane(3).normal.z, 0.8);
    }
}

TEST(ValidationScene, ColourMustBeFiniteAndNonNegative) {
    for (const lanecast::Color c : {lanecast::Color{-0.1f, 0, 0}, {0, kNaNf, 0}, {0, 0, kInff}, {-kInff, 1, 1}}) {
        ObjectDesc s = sphere({0, 0, 0}, 1), p = plane({0, 0, 0}, {0, 1, 0});
        s.sphere.color = c, p.plane.color = c;
        expect_error(with_bad(s), "object 3 (sphere): color: components must be finite and >= 0");
        expect_error(with_bad(p), "object 3 (plane): color: components must be finite and >= 0");
    }
    expect_error(SceneBuilder().background({0, -1, 0}), "background: components must be finite and >= 0");
}

TEST(ValidationScene, FirstInvalidObjectIsNamed) {
    auto b = builder_for({sphere({0, 0, 0}, 1), sphere({0, 0, 0}, -1), plane({0, 0, 0}, {0, 0, 0})}, all_configs().front());
    expect_error(b, "object 1 (sphere): radius");
}

TEST(ValidationScene, EpsilonMustBeFiniteAndNonNegative) {
    for (const double e : {-1e-9, -1.0, kNaN, kInf, -kInf})
        expect_error(SceneBuilder().add(lanecast::SphereDesc{}).epsilon(e), "epsilon: must be finite and >= 0");
    EXPECT_TRUE(SceneBuilder().epsilon(0).build().has_value());
}

// |x| > 1.8e19 overflows float when squared: refused when float queries are asked for,
// accepted for double only, and then float queries are refused at query time.
TEST(ValidationScene, FloatOverflowRefusedUnlessDoubleOnly) {
    const std::vector<std::pair<ObjectDesc, std::string>> huge = {
        {sphere({2e19, 0, 0}, 1), "object 3 (sphere): center/radius: beyond 1.8e19"},
        {sphere({0, 0, -1e19}, 1e19), "object 3 (sphere): center/radius: beyond 1.8e19"},
        {sphere({0, 0, 0}, 3e19), "object 3 (sphere): center/radius: beyond 1.8e19"},
        {plane({0, -2e19, 0}, {0, 1, 0}), "object 3 (plane): point: beyond 1.8e19"},
    };
    for (const auto& [object, message] : huge) {
        SCOPED_TRACE(message);
        expect_error(with_bad(object), message, Precisions::both);
        expect_error(with_bad(object), message, Precisions::float_only);
        auto scene = with_bad(object).build(Precisions::double_only);
        ASSERT_TRUE(scene.has_value()) << scene.error();
        const lanecast::Ray<float> rf{0, 0, 5, 0, 0, -1};
        lanecast::Hit<float> hf;
        EXPECT_EQ(scene->intersect(std::span<const lanecast::Ray<float>>(&rf, 1), std::span<lanecast::Hit<float>>(&hf, 1)),
                  lanecast::Status::unsupported_precision);
        const lanecast::Ray<double> rd{0, 0, 5, 0, 0, -1};
        lanecast::Hit<double> hd;
        ASSERT_EQ(scene->intersect(std::span<const lanecast::Ray<double>>(&rd, 1), std::span<lanecast::Hit<double>>(&hd, 1)),
                  lanecast::Status::ok);
    }
    EXPECT_TRUE(with_bad(sphere({1e19, 0, 0}, 1)).build(Precisions::both).has_value()) << "1e19 squared fits in float";
}

// Double queries on a double-only scene at 2e19 are answered exactly.
TEST(ValidationScene, DoubleOnlySceneAnswersFarObjects) {
    auto scene = builder_for({sphere({2e19, 0, 0}, 1)}, all_configs().front()).build(Precisions::double_only);
    ASSERT_TRUE(scene.has_value()) << scene.error();
    const lanecast::Ray<double> r{2e19, 0, 10, 0, 0, -1};
    lanecast::Hit<double> h;
    ASSERT_EQ(scene->intersect(std::span<const lanecast::Ray<double>>(&r, 1), std::span<lanecast::Hit<double>>(&h, 1)),
              lanecast::Status::ok);
    EXPECT_EQ(h.id, 0);
    EXPECT_EQ(h.t, 9.0);
}

}  // namespace
}  // namespace lctest

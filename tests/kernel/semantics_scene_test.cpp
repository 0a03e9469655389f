// What a built scene reports (describe(), accessors) and the Status of refused queries:
// unsupported precision and stream size mismatch.
#include "packets.hpp"
#include "random_scene.hpp"

namespace lctest {
namespace {

using lanecast::Hit;
using lanecast::Ray;
using lanecast::Status;

TEST(SemanticsScene, DescribeNamesKernelQuadraticAndIsa) {
    struct Kind {
        std::vector<ObjectDesc> objects;
        const char* kernel;
    };
    const ObjectDesc s = sphere({0, 0, 0}, 1), p = plane({0, 0, 0}, {0, 1, 0});
    const std::vector<Kind> kinds = {{{}, "kernel=empty"},
                                     {{s, s}, "kernel=spheres-only"},
                                     {{p}, "kernel=planes-only"},
                                     {{p, s, s}, "kernel=mixed"}};
    for_each_config([&](const Config& c) {
        for (const Kind& k : kinds) {
            auto scene = builder_for(k.objects, c).build();
            ASSERT_TRUE(scene.has_value()) << scene.error();
            const std::string d = scene->describe();
            EXPECT_NE(d.find(k.kernel), std::string::npos) << d;
            EXPECT_NE(d.find(std::string("quadratic=") + name(c.quadratic)), std::string::npos) << d;
            EXPECT_NE(d.find(std::string("isa=") + lanecast::to_string(c.isa)), std::string::npos) << d;
            std::size_t spheres = 0;
            for (const auto& o : k.objects) spheres += o.is_sphere;
            EXPECT_NE(d.find("objects=" + std::to_string(k.objects.size())), std::string::npos) << d;
            EXPECT_NE(d.find("spheres=" + std::to_string(spheres) + " planes=" + std::to_string(k.objects.size() - spheres)),
                      std::string::npos)
                << d;
            EXPECT_EQ(scene->isa(), c.isa);
            EXPECT_EQ(scene->quadratic(), c.quadratic);
            EXPECT_EQ(scene->size(), k.objects.size());
            EXPECT_EQ(scene->sphere_count(), spheres);
        }
    });
}

TEST(SemanticsScene, AccessorsReturnInsertionOrderAndNormalizedNormals) {
    auto scene = builder_for({sphere({1, 2, 3}, 4), plane({5, 6, 7}, {0, 3, 4})}, all_configs().front(), 0.001)
                     .background({0.1f, 0.2f, 0.3f})
                     .build();
    ASSERT_TRUE(scene.has_value()) << scene.error();
    ASSERT_TRUE(scene->is_sphere(0));
    ASSERT_FALSE(scene->is_sphere(1));
    EXPECT_EQ(scene->sphere(0).center.z, 3);
    EXPECT_EQ(scene->sphere(0).radius, 4);
    EXPECT_EQ(scene->plane(1).point.y, 6);
    EXPECT_DOUBLE_EQ(scene->plane(1).normal.y, 0.6);
    EXPECT_DOUBLE_EQ(scene->plane(1).normal.z, 0.8);
    EXPECT_EQ(scene->epsilon(), 0.001);
    EXPECT_EQ(scene->background(), (lanecast::Color{0.1f, 0.2f, 0.3f}));
    EXPECT_TRUE(scene->supports_float());
    EXPECT_TRUE(scene->supports_double());
}

// Every query in precision T on a scene built without it.
template <class T>
void expect_refused(const lanecast::Scene& scene) {
    const Ray<T> r{0, 0, 5, 0, 0, -1};
    Ray<T> rays[8] = {r, r, r, r, r, r, r, r};
    lanecast::HitPacket<T> h = garbage_hits<T>();
    EXPECT_EQ(scene.intersect(pack(rays), h), Status::unsupported_precision);
    EXPECT_EQ(scene.intersect(pack_coherent(rays, T(0), T(0), T(-1)), h), Status::unsupported_precision);
    std::vector<Hit<T>> out(8);
    EXPECT_EQ(scene.intersect(std::span<const Ray<T>>(rays, 8), std::span<Hit<T>>(out)), Status::unsupported_precision);
}

TEST(SemanticsScene, UnsupportedPrecisionIsRefused) {
    const auto objects = std::vector<ObjectDesc>{sphere({0, 0, 0}, 1)};
    for_each_config([&](const Config& c) {
        auto f = builder_for(objects, c).build(lanecast::Precisions::float_only);
        auto d = builder_for(objects, c).build(lanecast::Precisions::double_only);
        ASSERT_TRUE(f.has_value() && d.has_value());
        EXPECT_TRUE(f->supports_float() && !f->supports_double());
        EXPECT_TRUE(!d->supports_float() && d->supports_double());
        expect_refused<double>(*f);
        expect_refused<float>(*d);
        lanecast::Frame frame;
        lanecast::RenderOptions opt;
        opt.precision = lanecast::Precision::f64;
        EXPECT_EQ(lanecast::render_into(frame, *f, {}, opt), Status::unsupported_precision);
        EXPECT_FALSE(lanecast::render(*f, {}, opt).has_value());
        opt.precision = lanecast::Precision::f32;
        EXPECT_EQ(lanecast::render_into(frame, *d, {}, opt), Status::unsupported_precision);
        lanecast::Image8 img;
        EXPECT_EQ(lanecast::render_image(img, *d, {}, opt), Status::unsupported_precision);
    });
}

template <class T>
class SemanticsStreamSize : public ::testing::Test {};
TYPED_TEST_SUITE(SemanticsStreamSize, RealTypes, RealTypeNames);

TYPED_TEST(SemanticsStreamSize, MismatchIsRefusedAndWritesNothing) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        auto scene = builder_for({sphere({0, 0, 0}, 1)}, c).build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        const std::vector<Ray<T>> rays(3, Ray<T>{0, 0, 5, 0, 0, -1});
        for (const std::size_t n : {std::size_t(0), std::size_t(2), std::size_t(4)}) {
            std::vector<Hit<T>> hits(n, Hit<T>{T(42), 7});
            EXPECT_EQ(scene->intersect(std::span<const Ray<T>>(rays), std::span<Hit<T>>(hits)), Status::size_mismatch);
            for (const auto& h : hits) EXPECT_TRUE(h.id == 7 && h.t == T(42)) << "nothing is written on a mismatch";
        }
    });
}

}  // namespace
}  // namespace lctest

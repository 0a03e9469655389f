// The .npy rays header: what is accepted, the exact one-line errors, the header we write.
#include <lanecast/scenefile/npy.hpp>

#include "npy_bytes.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace {

using namespace lanecast::scenefile;

TEST(NpyHeader, AcceptsWhatNumpyWrites) {
    const auto a = parse_npy_rays_dict("{'descr': '<f8', 'fortran_order': False, 'shape': (1000, 6), }   ");
    ASSERT_TRUE(a) << a.error();
    EXPECT_EQ(a->rows, 1000u);
    EXPECT_EQ(a->columns, 6u);
    EXPECT_EQ(a->item_size, 8u);
    const auto b = parse_npy_rays_dict("{\"shape\":(0,8),\"fortran_order\":False,\"descr\":\"<f4\"}");
    ASSERT_TRUE(b) << b.error();
    EXPECT_EQ(b->rows, 0u);
    EXPECT_EQ(b->columns, 8u);
    EXPECT_EQ(b->item_size, 4u);
}

struct BadDict {
    const char* dict;
    const char* message;
};

// Printed as its dict (a test failure shows the input, not the pointer bytes).
void PrintTo(const BadDict& b, std::ostream* os) { *os << b.dict; }

class NpyHeaderError : public ::testing::TestWithParam<BadDict> {};

TEST_P(NpyHeaderError, ExactMessage) {
    const auto r = parse_npy_rays_dict(GetParam().dict);
    ASSERT_FALSE(r) << GetParam().dict;
    EXPECT_EQ(r.error(), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(Messages, NpyHeaderError, ::testing::Values(
    BadDict{"{'descr': '<f8', 'fortran_order': False, 'shape': (5, 7), }", "shape (5, 7): expected (R, 6) or (R, 8)"},
    BadDict{"{'descr': '<f8', 'fortran_order': False, 'shape': (30,), }", "shape (30,): expected (R, 6) or (R, 8)"},
    BadDict{"{'descr': '<f8', 'fortran_order': False, 'shape': (2, 6, 1), }", "shape (2, 6, 1): expected (R, 6) or (R, 8)"},
    BadDict{"{'descr': '>f8', 'fortran_order': False, 'shape': (5, 6), }",
            "descr '>f8': expected '<f4' or '<f8' (little-endian float32 or float64)"},
    BadDict{"{'descr': '<i4', 'fortran_order': False, 'shape': (5, 6), }",
            "descr '<i4': expected '<f4' or '<f8' (little-endian float32 or float64)"},
    BadDict{"{'descr': '<f8', 'fortran_order': True, 'shape': (5, 6), }", "fortran_order True: expected C order (False)"},
    BadDict{"{'descr': '<f8', 'shape': (5, 6), }", "expected the keys 'descr', 'fortran_order' and 'shape'"},
    BadDict{"{'descr': '<f8', 'fortran_order': False, 'shape': (5, 6), 'x': 1}", "unknown key 'x'"},
    BadDict{"{'descr': '<f8', 'fortran_order': maybe, 'shape': (5, 6)}", "fortran_order: expected True or False"},
    BadDict{"{'descr': '<f8', 'fortran_order': False, 'shape': (-5, 6)}", "shape: expected a tuple of integers"},
    BadDict{"['descr']", "expected a dict"}),
    // Stable names: the case's index (its fields are pointers, which change per build).
    [](const ::testing::TestParamInfo<BadDict>& p) { return "case" + std::to_string(p.index); });

TEST(NpyHeader, WrittenHeaderIsPaddedTo64AndReadable) {
    for (std::size_t rows : {0ul, 7ul, 123456789ul}) {
        const std::string h = npy_header("[('id', '<i4'), ('t', '<f8')]", rows);
        EXPECT_EQ(h.size() % 64, 0u);
        const auto parts = lanecast::testing::npy_split(h);
        ASSERT_TRUE(parts.ok);
        EXPECT_EQ(parts.dict.rfind("{'descr': [('id', '<i4'), ('t', '<f8')], 'fortran_order': False, 'shape': (" +
                                       std::to_string(rows) + ",), }",
                                   0),
                  0u)
            << parts.dict;
    }
}

TEST(NpyHeader, WrittenHeaderTakesAnyShapeAndAReservedSize) {
    const std::vector<std::size_t> shape{37, 61};
    const auto two = lanecast::testing::npy_split(npy_header("'|u1'", shape));
    ASSERT_TRUE(two.ok);
    EXPECT_EQ(two.dict.rfind("{'descr': '|u1', 'fortran_order': False, 'shape': (37, 61), }", 0), 0u) << two.dict;
    // A header written before its row count is known has the length of any later one; the second
    // dtype puts one row's header in 128 bytes and 2^64 − 1 rows' in 192.
    for (const std::string descr :
         {"[('id', '<i4'), ('t', '<f4')]", "[('id', '<i4'), ('t', '<f8'), ('point', '<f8', (3,))]"}) {
        const std::size_t reserve = npy_header_reserve(descr);
        EXPECT_EQ(reserve % 64, 0u);
        for (std::size_t rows : {std::size_t(0), std::size_t(70000), ~std::size_t(0)}) {
            const std::string h = npy_header(descr, rows, reserve);
            EXPECT_EQ(h.size(), reserve) << descr;
            const auto parts = lanecast::testing::npy_split(h);
            ASSERT_TRUE(parts.ok);
            EXPECT_NE(parts.dict.find("'shape': (" + std::to_string(rows) + ",)"), std::string::npos) << parts.dict;
        }
    }
}

TEST(NpyHeader, ReadsEveryVersionAndRefusesOtherFiles) {
    lanecast::testing::TempDir dir;
    const std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (3, 8), }";
    for (int major : {1, 2, 3}) {
        SCOPED_TRACE(major);
        const std::string path = dir.write("r.npy", lanecast::testing::npy_file(dict, "data", major));
        std::FILE* f = std::fopen(path.c_str(), "rb");
        ASSERT_NE(f, nullptr);
        const auto r = read_npy_rays_header(f, "r.npy");
        ASSERT_TRUE(r) << r.error();
        EXPECT_EQ(r->rows, 3u);
        EXPECT_EQ(std::fgetc(f), 'd');  // left at the first data byte
        std::fclose(f);
    }
    const std::string path = dir.write("x.npy", "0,0,100,0,0,-1\n");
    std::FILE* f = std::fopen(path.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    const auto r = read_npy_rays_header(f, "x.npy");
    std::fclose(f);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), "x.npy: not a .npy file (no \\x93NUMPY magic)");
}

}  // namespace

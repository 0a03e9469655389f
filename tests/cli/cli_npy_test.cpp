// `cast --format npy`: the same answers as CSV, bit for bit; bad headers and data refused.
#include "cli_run.hpp"
#include "npy_bytes.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::csv_text;
using lanecast::testing::normalized;
using lanecast::testing::records_as_lines;
using lanecast::testing::random_rays;
using lanecast::testing::rays_dict;
using lanecast::testing::npy_file;
using lanecast::testing::npy_floats;
using lanecast::testing::npy_split;
using lanecast::testing::read_file;

TEST_F(CliTest, NpyAnswersEqualCsvAnswersExactly) {
    const std::uint64_t seed = 20261215;
    const std::size_t count = 70000;  // more than one 64 Ki-ray chunk
    const std::vector<double> rays = random_rays(count, 6, seed);
    dir.write("rays.csv", csv_text(rays, 6));
    for (bool single : {true, false}) {
        SCOPED_TRACE(std::string(single ? "float32" : "float64") + " seed " + std::to_string(seed));
        const char* precision = single ? "float" : "double";
        dir.write("rays.npy", npy_file(rays_dict(single ? "<f4" : "<f8", count, 6), npy_floats(rays, single)));
        const auto csv = run(std::string("cast --scene chapter3-opener --rays rays.csv -o hits.csv --precision ") + precision);
        ASSERT_EQ(csv.status, 0) << csv.err;
        const auto npy = run("cast --scene chapter3-opener --rays rays.npy -o hits.npy");
        ASSERT_EQ(npy.status, 0) << npy.err;
        const auto parts = npy_split(read_file(dir.file("hits.npy")));
        ASSERT_TRUE(parts.ok);
        const std::string descr = single ? "[('id', '<i4'), ('t', '<f4')]" : "[('id', '<i4'), ('t', '<f8')]";
        EXPECT_EQ(parts.dict.rfind("{'descr': " + descr + ", 'fortran_order': False, 'shape': (70000,), }", 0), 0u)
            << parts.dict;
        ASSERT_EQ(parts.data.size(), count * (single ? 8u : 12u));
        const std::string expected = normalized(read_file(dir.file("hits.csv")));
        EXPECT_TRUE(records_as_lines(parts.data, single ? 4 : 8) == expected);
        EXPECT_NE(expected.find("-1,inf"), std::string::npos);  // both hits and misses occur
        EXPECT_NE(expected.find("\n9,"), std::string::npos);
        // Standard input and output give the same bytes (npy to standard output when asked).
        const auto piped = run("cast --scene chapter3-opener --rays - --output-format npy < rays.npy");
        ASSERT_EQ(piped.status, 0) << piped.err;
        EXPECT_TRUE(piped.out == read_file(dir.file("hits.npy")));
    }
}

TEST_F(CliTest, NpyWithNoRaysIsAnEmptyArray) {
    dir.write("rays.npy", npy_file(rays_dict("<f8", 0, 8), ""));
    const auto r = run("cast --scene fig3-18-red-sphere --rays rays.npy -o hits.npy");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto parts = npy_split(read_file(dir.file("hits.npy")));
    ASSERT_TRUE(parts.ok);
    EXPECT_NE(parts.dict.find("'shape': (0,)"), std::string::npos);
    EXPECT_EQ(parts.data, "");
}

class CliNpyErrorTest : public CliTest {
protected:
    /// Status 2, one line starting "lanecast: MESSAGE", no output file, the old one intact.
    void expect_refused(const std::string& file, const std::string& args, const std::string& message) {
        dir.write("rays.npy", file);
        dir.write("hits.npy", "old");
        const auto r = run("cast --scene fig3-18-red-sphere --rays rays.npy -o hits.npy " + args);
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err.rfind("lanecast: " + message, 0), 0u) << r.err;
        EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
        EXPECT_EQ(read_file(dir.file("hits.npy")), "old");
        EXPECT_EQ(dir.entries(), (std::vector<std::string>{"hits.npy", "rays.npy"}));
    }
};

TEST_F(CliNpyErrorTest, BadHeadersAndData) {
    const std::string six = npy_floats({0, 0, 100, 0, 0, -1}, false);
    expect_refused(npy_file(rays_dict("<f8", 1, 7), six), "",
                   "rays.npy: npy header: shape (1, 7): expected (R, 6) or (R, 8)\n");
    expect_refused(npy_file(rays_dict(">f8", 1, 6), six), "", "rays.npy: npy header: descr '>f8': expected '<f4' or '<f8'");
    expect_refused(npy_file("{'descr': '<f8', 'fortran_order': True, 'shape': (1, 6), }", six), "",
                   "rays.npy: npy header: fortran_order True: expected C order (False)\n");
    expect_refused(npy_file(rays_dict("<f8", 3, 6), six + six), "",
                   "rays.npy: truncated: the npy header declares 3 rays, the data holds 2\n");
    expect_refused(npy_file(rays_dict("<f8", 1, 6), six + "x"), "",
                   "rays.npy: more data after the 1 rays the npy header declares\n");
    expect_refused("\x93NUMPY", "", "rays.npy: not a .npy file (no \\x93NUMPY magic)\n");
    expect_refused(npy_file(rays_dict("<f4", 1, 6), npy_floats({0, 0, 100, 0, 0, -1}, true)), "--precision double",
                   "--precision double: rays.npy holds float rays (an npy cast answers in the rays' own precision)\n");
}

}  // namespace

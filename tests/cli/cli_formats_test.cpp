// Formats by content and by name (docs/design.md §11): npy rays need no extension, either rays
// format gives either answers format, `render --hits h.npy` holds the CSV hits, and an output
// name whose extension contradicts what would be written is refused before anything runs.
#include "cli_run.hpp"
#include "npy_bytes.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::csv_text;
using lanecast::testing::normalized;
using lanecast::testing::npy_file;
using lanecast::testing::npy_floats;
using lanecast::testing::npy_split;
using lanecast::testing::random_rays;
using lanecast::testing::rays_dict;
using lanecast::testing::read_file;
using lanecast::testing::records_as_lines;
using Names = std::vector<std::string>;

constexpr std::size_t kFormatRays = 70000;  // CSV of several 1 MiB line blocks, npy of two 64 Ki-ray chunks
const char* const kCastOpener = "cast --scene chapter3-opener ";

class CliFormats : public CliTest {
protected:
    /// rays.csv and, as `npy_name`, the same rays in float64 (float32 if `single`).
    void write_rays(const std::string& npy_name, bool single) {
        const std::vector<double> rays = random_rays(kFormatRays, 8, 20261225);
        dir.write("rays.csv", csv_text(rays, 8));
        dir.write(npy_name, npy_file(rays_dict(single ? "<f4" : "<f8", kFormatRays, 8), npy_floats(rays, single)));
    }
    /// CSV rays to CSV answers, the reference every other pairing must equal.
    std::string csv_answers(const char* precision) {
        const auto r = run(std::string(kCastOpener) + "--rays rays.csv -o ref.csv --precision " + precision);
        EXPECT_EQ(r.status, 0) << r.err;
        return read_file(dir.file("ref.csv"));
    }
    /// Status 2, exactly `message` on one line, the kept files unchanged and nothing else.
    void expect_refused(const std::string& args, const std::string& message) {
        const auto r = run(args);
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err, "lanecast: " + message + "\n");
        EXPECT_EQ(r.out, "");
        expect_kept({"rays.csv"});
    }
};

TEST_F(CliFormats, NpyRaysWithoutAnExtensionAreReadAsNpy) {
    write_rays("rays", false);
    const std::string expected = csv_answers("double");
    const auto named = run(std::string(kCastOpener) + "--rays rays -o hits.csv");
    ASSERT_EQ(named.status, 0) << named.err;
    EXPECT_TRUE(read_file(dir.file("hits.csv")) == expected);
    const auto piped = run(std::string(kCastOpener) + "--rays -", "cat rays |");  // detected through a pipe too
    ASSERT_EQ(piped.status, 0) << piped.err;
    EXPECT_TRUE(piped.out == expected);
    const auto forced = run(std::string(kCastOpener) + "--rays rays --format csv");  // --format overrides the content
    EXPECT_EQ(forced.status, 2);
    EXPECT_EQ(forced.err.rfind("lanecast: rays: line 1: ", 0), 0u) << forced.err;
}

TEST_F(CliFormats, CsvRaysGiveNpyAnswers) {
    write_rays("rays.npy", true);
    for (const char* precision : {"float", "double"}) {
        SCOPED_TRACE(precision);
        const bool single = std::string(precision) == "float";
        const std::string expected = normalized(csv_answers(precision));
        const auto r = run(std::string(kCastOpener) + "--rays rays.csv -o hits.npy --precision " + precision);
        ASSERT_EQ(r.status, 0) << r.err;
        const auto parts = npy_split(read_file(dir.file("hits.npy")));
        ASSERT_TRUE(parts.ok);
        const std::string descr = single ? "[('id', '<i4'), ('t', '<f4')]" : "[('id', '<i4'), ('t', '<f8')]";
        EXPECT_EQ(parts.dict.rfind("{'descr': " + descr + ", 'fortran_order': False, 'shape': (70000,), }", 0), 0u)
            << parts.dict;
        ASSERT_EQ(parts.data.size(), kFormatRays * (single ? 8u : 12u));
        EXPECT_TRUE(records_as_lines(parts.data, single ? 4 : 8) == expected);
        // Occlusion: one '|u1' per ray, equal to the CSV 1/0 lines.
        const auto occ = run(std::string(kCastOpener) + "--rays rays.csv -o occ.npy --query occluded --precision " + precision);
        ASSERT_EQ(occ.status, 0) << occ.err;
        const auto csv = run(std::string(kCastOpener) + "--rays rays.csv --query occluded --precision " + precision);
        const auto occ_parts = npy_split(read_file(dir.file("occ.npy")));
        ASSERT_TRUE(occ_parts.ok);
        EXPECT_NE(occ_parts.dict.find("'shape': (70000,)"), std::string::npos) << occ_parts.dict;
        std::string lines;
        for (const char b : occ_parts.data) lines += b ? "1\n" : "0\n";
        EXPECT_TRUE(lines == csv.out);
    }
}

TEST_F(CliFormats, NpyRaysGiveCsvAnswers) {
    write_rays("rays.npy", false);
    const std::string expected = csv_answers("double");
    const auto file = run(std::string(kCastOpener) + "--rays rays.npy -o hits.txt");
    ASSERT_EQ(file.status, 0) << file.err;
    EXPECT_TRUE(read_file(dir.file("hits.txt")) == expected);
    const auto out = run(std::string(kCastOpener) + "--rays rays.npy");  // standard output: CSV unless asked
    ASSERT_EQ(out.status, 0) << out.err;
    EXPECT_TRUE(out.out == expected);
}

TEST_F(CliFormats, AContradictingExtensionIsRefusedAndNothingWritten) {
    dir.write("rays.csv", "0,0,100,0,0,-1\n");
    for (const char* name : {"out.jpg", "x.npy", "out.png", "h.png"}) keep(name, "old");
    expect_refused("render -o out.jpg", "out.jpg: the extension .jpg names JPEG, but render writes PNG");
    expect_refused(std::string(kCastOpener) + "--rays rays.csv --output-format csv -o x.npy",
                   "x.npy: the extension .npy names npy, but --output-format csv writes CSV");
    expect_refused(std::string(kCastOpener) + "--rays rays.csv -o out.png",
                   "out.png: the extension .png names PNG, but cast writes CSV (.csv, .txt) or npy (.npy)");
    expect_refused(std::string(kCastOpener) + "--rays rays.csv --output-format npy -o x.csv",
                   "x.csv: the extension .csv names CSV, but --output-format npy writes npy");
    expect_refused("render -o r.png --hits h.png",
                   "h.png: the extension .png names PNG, but --hits writes CSV (.csv, .txt) or npy (.npy)");
    expect_refused("render -o r.png --hits-format csv --hits x.npy",
                   "x.npy: the extension .npy names npy, but --hits-format csv writes CSV");
}

TEST_F(CliFormats, CsvRaysToNpyOnAPipeAreRefused) {
    dir.write("rays.csv", "0,0,100,0,0,-1\n");
    const auto r = run_piped(std::string(kCastOpener) + "--rays rays.csv --output-format npy", "cat");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "lanecast: <stdout>: npy answers to CSV rays need a file (their header, which counts them, is "
                     "written last)\n");
}

TEST_F(CliFormats, RenderHitsNpyEqualTheCsvHits) {
    for (const char* precision : {"float", "double"}) {
        SCOPED_TRACE(precision);
        const bool single = std::string(precision) == "float";
        const std::string view = std::string("render --quiet --hres 61 --vres 37 --precision ") + precision;
        ASSERT_EQ(run(view + " -o a.png --hits h.csv").status, 0);
        const auto r = run(view + " -o b.png --hits h.npy");
        ASSERT_EQ(r.status, 0) << r.err;
        const auto parts = npy_split(read_file(dir.file("h.npy")));
        ASSERT_TRUE(parts.ok);
        const std::string descr = single ? "[('id', '<i4'), ('t', '<f4')]" : "[('id', '<i4'), ('t', '<f8')]";
        EXPECT_EQ(parts.dict.rfind("{'descr': " + descr + ", 'fortran_order': False, 'shape': (37, 61), }", 0), 0u)
            << parts.dict;
        ASSERT_EQ(parts.data.size(), 61u * 37u * (single ? 8u : 12u));
        EXPECT_TRUE(records_as_lines(parts.data, single ? 4 : 8) == normalized(read_file(dir.file("h.csv"))));
        EXPECT_TRUE(read_file(dir.file("a.png")) == read_file(dir.file("b.png")));
    }
}

}  // namespace

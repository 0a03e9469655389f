// PNG output decoded back with libpng's own reader; failures leave existing files alone.
#include <lanecast/scenefile/png_writer.hpp>

#include "png_read.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

namespace {

using lanecast::Image8;
using lanecast::scenefile::save_png;
using lanecast::scenefile::write_png;
using namespace lanecast::testing;

Image8 gradient(int w, int h) {
    Image8 img{w, h, {}};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) img.rgb.push_back(std::uint8_t((x * 40 + y * 7 + c * 90) % 256));
    return img;
}

TEST(PngWriter, RoundTripsExactly) {
    TempDir dir;
    const Image8 img = gradient(5, 3);  // odd sizes: rows are not padded
    ASSERT_FALSE(save_png(dir.file("a.png"), img));
    EXPECT_EQ(png_header_size(read_file(dir.file("a.png"))), (std::pair<long, long>{5, 3}));
    const DecodedPng back = read_png(dir.file("a.png"));
    ASSERT_TRUE(back.ok);
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.rgb, img.rgb);
}

TEST(PngWriter, BadImageLeavesExistingFile) {
    TempDir dir;
    const std::string path = dir.write("a.png", "old");
    Image8 img = gradient(4, 4);
    img.rgb.pop_back();
    const auto err = save_png(path, img);
    ASSERT_TRUE(err);
    EXPECT_EQ(*err, path + ": image size does not match its pixel buffer");
    EXPECT_EQ(read_file(path), "old");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.png"});
}

TEST(PngWriter, LibpngWriteErrorIsCaught) {
    TempDir dir;
    const std::string path = dir.write("ro.png", "");
    std::FILE* read_only = std::fopen(path.c_str(), "rb");
    ASSERT_NE(read_only, nullptr);
    const auto err = write_png(read_only, gradient(8, 8), "ro.png");
    std::fclose(read_only);
    ASSERT_TRUE(err);
    EXPECT_EQ(*err, "ro.png: Write Error: Bad file descriptor");
}

TEST(PngWriter, MissingDirectoryIsAnError) {
    TempDir dir;
    const auto err = save_png(dir.file("nodir/a.png"), gradient(2, 2));
    ASSERT_TRUE(err);
    EXPECT_EQ(*err, dir.file("nodir/a.png") + ": cannot create file: No such file or directory");
}

}  // namespace

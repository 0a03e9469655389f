// A host that reads a scene file with lanecast::scenefile (the tool's formats) and writes the
// render as a PNG: host_scene SCENE.json OUT.png. Exit status 2 on any error, with one line.
#include <lanecast/lanecast.hpp>
#include <lanecast/scenefile/png_writer.hpp>
#include <lanecast/scenefile/scene_file.hpp>

#include <cstdio>
#include <string>

namespace {
int fail(const std::string& message) {
    std::fprintf(stderr, "host_scene: %s\n", message.c_str());
    return 2;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) return fail("usage: host_scene SCENE.json OUT.png");
    const auto desc = lanecast::scenefile::load_scene_file(argv[1]);
    if (!desc) return fail(desc.error());
    const auto scene = lanecast::scenefile::build_scene(*desc);
    if (!scene) return fail(scene.error());
    lanecast::Image8 image;
    if (const auto s = lanecast::render_image(image, *scene, desc->view); s != lanecast::Status::ok)
        return fail(desc->origin + ": render: " + lanecast::to_string(s));
    if (const auto err = lanecast::scenefile::save_png(argv[2], image)) return fail(*err);
    std::printf("%s: %dx%d, %zu objects -> %s\n", desc->name.c_str(), image.width, image.height, scene->size(), argv[2]);
}

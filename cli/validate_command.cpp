// versor validate SCENE: load, report, summarize.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "commands.hpp"
#include "scene_input.hpp"

namespace versor::cli {

namespace {
const char* interpName(scene::Interpolation i) {
    switch (i) {
        case scene::Interpolation::Step: return "step";
        case scene::Interpolation::Linear: return "linear";
        case scene::Interpolation::Cubic: return "cubic";
    }
    return "?";
}
const char* loopName(scene::LoopMode m) {
    switch (m) {
        case scene::LoopMode::Hold: return "hold";
        case scene::LoopMode::Repeat: return "repeat";
        case scene::LoopMode::PingPong: return "pingpong";
        case scene::LoopMode::Continue: return "continue";
    }
    return "?";
}

void printSummary(const scene::Scene& s) {
    const scene::Output& out = s.output;
    std::printf("%s: ok\n", s.file.c_str());
    std::printf("  output: %dx%d, %g fps, %lld frames (0 to %lld, t = 0 to %.3f s), %d samples%s\n", out.width,
                out.height, out.fps, static_cast<long long>(out.frameCount), static_cast<long long>(out.frameCount - 1),
                out.timeOfFrame(out.frameCount - 1), out.samples, out.transparent() ? ", transparent background" : "");
    std::printf("  camera: %s\n", s.camera ? "given" : "framed automatically");
    std::printf("  lights: %zu%s\n", s.lights.size(), s.lights.empty() ? " (the default rig)" : "");
    std::printf("  objects: %zu\n", s.objects.size());
    constexpr double deg = 180 / std::numbers::pi;
    for (const scene::Object& o : s.objects) {
        std::printf("  object \"%s\": mesh %s, %zu triangles", o.name.c_str(), o.meshName.c_str(),
                    o.mesh ? o.mesh->triangleCount() : std::size_t(0));
        if (o.parent) std::printf(", parent \"%s\"", s.objects[*o.parent].name.c_str());
        const scene::RotationTrack& t = o.track;
        if (t.spin)
            std::printf(", spin %g°/s about (%g, %g, %g)\n", t.spin->speed * deg, t.spin->axis.x, t.spin->axis.y,
                        t.spin->axis.z);
        else if (t.keys.size() > 1)
            std::printf(", %zu keys, loop %s\n", t.keys.size(), loopName(t.loop));
        else
            std::printf(", static\n");
        for (std::size_t k = 0; k < t.segments.size(); ++k) {
            const scene::Key& a = t.keys[k];
            const scene::Segment& seg = t.segments[k];
            const double angle = std::abs(seg.angle) * deg;
            // The axis the motion turns about counter-clockwise, rounding noise removed.
            scene::Vec3 axis = seg.angle < 0 ? -seg.axis : seg.axis;
            for (int c = 0; c < 3; ++c) axis[c] = std::abs(axis[c]) < 1e-12 ? 0.0 : axis[c];
            std::printf("    segment %zu: %.3f s to %.3f s, %s, ease %s, %g° about (%.4g, %.4g, %.4g)", k, a.time,
                        t.keys[k + 1].time, interpName(a.interp), a.ease.describe().c_str(), angle, axis.x, axis.y,
                        axis.z);
            const double turns = std::floor(angle / 360 + 1e-9);
            if (turns >= 1) std::printf(", %g whole turn%s", turns, turns == 1 ? "" : "s");
            std::printf("\n");
        }
    }
}
}  // namespace

Command addValidateCommand(CLI::App& app) {
    struct Options {
        std::string path;
        SceneInputOptions input;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("validate", "Check a scene file and summarize it");
    cmd->add_option("scene", o->path, "Scene file (TOML)")->required();
    addSceneInputOptions(*cmd, o->input);
    return [o]() {
        const auto scene = loadSceneReporting(o->path, o->input);
        if (!scene) return int(kBadInput);
        printSummary(*scene);
        return int(kSuccess);
    };
}

}  // namespace versor::cli

// versor sample SCENE: every object's evaluated state per frame, as JSON
// Lines or CSV, with doubles printed to round-trip exactly.
#include <charconv>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "scene_input.hpp"
#include "versor/base/text_escaping.hpp"
#include "versor/render/camera_rig.hpp"
#include "versor/scene/animation.hpp"
#include "versor/sequence/frames.hpp"

namespace versor::cli {

namespace {
// The shortest text that reads back as the same double.
void appendNumber(std::string& out, double v) {
    if (v == 0) v = 0;  // -0 prints as 0: the same rotation, and readers that compare text agree
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, result.ptr);
}

void appendJsonString(std::string& out, const std::string& s) { ((out += '"') += base::jsonEscaped(s)) += '"'; }

void appendNumbers(std::string& out, const double* v, int n, bool csv) {
    for (int k = 0; k < n; ++k) (k || csv ? out += "," : out), appendNumber(out, v[k]);
}

// One line a frame: the camera as the renderer places it at that frame
// (render::makeView, with the objects evaluated at the frame's time).
int printCameraPoses(const scene::Scene& scene, const std::vector<std::int64_t>& frames, bool csv) {
    const double aspect = double(scene.output.width) / double(scene.output.height);
    const render::BoundingSphere bounds = render::animationBounds(scene);
    std::string line;
    if (csv) {
        line = "frame,time,px,py,pz,tx,ty,tz,ux,uy,uz";
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) line += ",v" + std::to_string(r) + std::to_string(c);
        std::puts(line.c_str());
    }
    std::vector<scene::ObjectState> states;
    for (const std::int64_t f : frames) {
        const double time = scene.output.timeOfFrame(f);
        scene::evaluateScene(scene, time, states);
        const render::CameraPose pose = render::cameraPose(scene, bounds, aspect, states);
        const render::View view = render::makeView(scene, bounds, aspect, &states);
        const double* v = &view.view[0][0];
        line.clear();
        if (csv) {
            line += std::to_string(f) + ",";
            appendNumber(line, time);
            for (const glm::dvec3* p : {&pose.position, &pose.target, &pose.up}) appendNumbers(line, &(*p)[0], 3, true);
            appendNumbers(line, v, 16, true);
        } else {
            line += "{\"frame\":" + std::to_string(f) + ",\"time\":";
            appendNumber(line, time);
            line += ",\"camera\":{\"position\":[";
            appendNumbers(line, &pose.position[0], 3, false);
            line += "],\"target\":[";
            appendNumbers(line, &pose.target[0], 3, false);
            line += "],\"up\":[";
            appendNumbers(line, &pose.up[0], 3, false);
            line += "],\"view\":[";
            appendNumbers(line, v, 16, false);
            line += "]}}";
        }
        std::puts(line.c_str());
    }
    return std::fflush(stdout) == 0 ? int(kSuccess) : int(kSystemFailure);
}

void appendCsvString(std::string& out, const std::string& s) {
    out += '"';
    for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    out += '"';
}
}  // namespace

Command addSampleCommand(CLI::App& app) {
    struct Options {
        std::string path, frames, format = "jsonl";
        bool camera = false;
        SceneInputOptions input;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("sample", "Print every object's evaluated rotation, position, world matrix and morph weights per frame");
    cmd->add_option("scene", o->path, "Scene file (TOML)")->required();
    cmd->add_option("--frames", o->frames, "Frames: N, A-B (inclusive), A-B:STEP, or a list of them, e.g. 3,7-9 (default: all)");
    cmd->add_option("--format", o->format, "Output format")->check(CLI::IsMember({"jsonl", "csv"}));
    cmd->add_flag("--camera-pose", o->camera,
                  "Print the camera's pose per frame instead (position, target, up and the 16 numbers of its view matrix, "
                  "column by column), as the renderer places it");
    addSceneInputOptions(*cmd, o->input);
    return {cmd, [o]() {
        const auto scene = loadSceneReporting(o->path, o->input);
        if (!scene) return int(kBadInput);
        const auto selected = sequence::selectFrameList(o->frames, scene->output.frameCount);
        if (!selected) {
            std::cerr << "versor sample: --frames: " << selected.error().message << "\n";
            return int(kBadInput);
        }
        const bool csv = o->format == "csv";
        if (o->camera) return printCameraPoses(*scene, *selected, csv);
        std::string line;
        if (csv) {
            line = "frame,time,object,w,x,y,z";
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) line += ",m" + std::to_string(r) + std::to_string(c);
            line += ",px,py,pz,weights";  // weights last: a cell of its own that may be empty
            std::puts(line.c_str());
        }
        std::vector<scene::ObjectState> states;
        for (const std::int64_t f : *selected) {
            const double time = scene->output.timeOfFrame(f);
            scene::evaluateScene(*scene, time, states);
            for (std::size_t i = 0; i < scene->objects.size(); ++i) {
                if (scene->objects[i].overlayOf) continue;  // an overlay's rotation is its object's
                const Quatd& q = states[i].rotation;
                const double* m = &states[i].world[0][0];  // column-major
                line.clear();
                if (csv) {
                    line += std::to_string(f) + ",";
                    appendNumber(line, time);
                    line += ",";
                    appendCsvString(line, scene->objects[i].name);
                    for (double v : {q.w(), q.x(), q.y(), q.z()}) line += ",", appendNumber(line, v);
                    for (int k = 0; k < 16; ++k) line += ",", appendNumber(line, m[k]);
                    appendNumbers(line, m + 12, 3, true);  // the world translation
                    // Morph target weights, space-separated in one cell (empty without targets).
                    line += ",";
                    for (std::size_t w = 0; w < states[i].morphWeights.size(); ++w) (w ? line += " " : line), appendNumber(line, states[i].morphWeights[w]);
                } else {
                    line += "{\"frame\":" + std::to_string(f) + ",\"time\":";
                    appendNumber(line, time);
                    line += ",\"object\":";
                    appendJsonString(line, scene->objects[i].name);
                    line += ",\"wxyz\":[";
                    const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
                    for (int k = 0; k < 4; ++k) (k ? line += "," : line), appendNumber(line, wxyz[k]);
                    line += "],\"position\":[";
                    for (int k = 12; k < 15; ++k) (k > 12 ? line += "," : line), appendNumber(line, m[k]);
                    line += "],\"world\":[";
                    for (int k = 0; k < 16; ++k) (k ? line += "," : line), appendNumber(line, m[k]);
                    line += "]";
                    if (!states[i].morphWeights.empty()) {  // the mesh's morph target weights at this time
                        line += ",\"weights\":[";
                        for (std::size_t w = 0; w < states[i].morphWeights.size(); ++w) (w ? line += "," : line), appendNumber(line, states[i].morphWeights[w]);
                        line += "]";
                    }
                    line += "}";
                }
                std::puts(line.c_str());
            }
        }
        return std::fflush(stdout) == 0 ? int(kSuccess) : int(kSystemFailure);
    }};
}

}  // namespace versor::cli

// versor sample SCENE: every object's evaluated state per frame, as JSON
// Lines or CSV, with doubles printed to round-trip exactly.
#include <charconv>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "scene_input.hpp"
#include "versor/base/text_escaping.hpp"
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

void appendCsvString(std::string& out, const std::string& s) {
    out += '"';
    for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    out += '"';
}
}  // namespace

Command addSampleCommand(CLI::App& app) {
    struct Options {
        std::string path, frames, format = "jsonl";
        SceneInputOptions input;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("sample", "Print every object's evaluated rotation, world matrix and morph weights per frame");
    cmd->add_option("scene", o->path, "Scene file (TOML)")->required();
    cmd->add_option("--frames", o->frames, "Frames: N, A-B (inclusive), A-B:STEP, or a list of them, e.g. 3,7-9 (default: all)");
    cmd->add_option("--format", o->format, "Output format")->check(CLI::IsMember({"jsonl", "csv"}));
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
        std::string line;
        if (csv) {
            line = "frame,time,object,w,x,y,z";
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) line += ",m" + std::to_string(r) + std::to_string(c);
            line += ",weights";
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

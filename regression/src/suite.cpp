#include "versor/regression/suite.hpp"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <iostream>

#include "versor/base/file_access.hpp"
#include "versor/base/number_text.hpp"
#include "versor/base/shell_word.hpp"
#include "versor/regression/golden_manifest.hpp"

namespace versor::regression {

namespace {
namespace fs = std::filesystem;

std::string shown(const std::string& s) { return base::printable(s, 4096); }
}  // namespace

bool isSceneFile(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".toml" || ext == ".gltf" || ext == ".glb";
}

base::Result<SceneSuite> expandScenes(const std::vector<std::string>& arguments) {
    SceneSuite suite;
    for (const std::string& a : arguments) {
        std::error_code ec;
        if (fs::is_directory(a, ec)) {
            std::vector<std::string> found;
            for (fs::directory_iterator it(a, ec), end; !ec && it != end; it.increment(ec)) {
                std::error_code typeError;
                if (isSceneFile(it->path()) && !it->is_directory(typeError)) found.push_back(it->path().string());
            }
            if (ec) return base::Error::badInput(shown(a) + ": cannot list the folder: " + ec.message());
            if (found.empty()) return base::Error::badInput(shown(a) + ": a folder with no scene (*.toml, *.gltf, *.glb) in it");
            std::sort(found.begin(), found.end());
            suite.scenes.insert(suite.scenes.end(), found.begin(), found.end());
            suite.enumerated = true;
        } else if (a.find_first_of("*?[") != std::string::npos && !fs::exists(a, ec)) {
            glob_t matches{};
            const int status = ::glob(a.c_str(), 0, nullptr, &matches);  // glob sorts its matches
            std::size_t taken = 0;
            if (status == 0)
                for (std::size_t i = 0; i < matches.gl_pathc; ++i) {
                    std::error_code typeError;
                    if (fs::is_directory(matches.gl_pathv[i], typeError)) {
                        std::cout << "note: " << shown(matches.gl_pathv[i]) << " matches " << shown(a) << " but is a folder: skipped\n";
                        continue;
                    }
                    suite.scenes.emplace_back(matches.gl_pathv[i]);
                    ++taken;
                }
            globfree(&matches);
            if (status != 0 || taken == 0) return base::Error::badInput(shown(a) + ": no scene matches the pattern");
            suite.enumerated = true;
        } else {
            suite.scenes.push_back(a);
        }
    }
    return suite;
}

std::vector<std::string> goldenFoldersWithoutScene(const fs::path& root, const std::set<std::string>& sceneNames,
                                                   const std::string& extension) {
    std::vector<std::string> orphans;
    std::error_code ec;
    for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code typeError;
        if (!it->is_directory(typeError) || it->is_symlink(typeError)) continue;
        const std::string name = it->path().filename().string();
        if (sceneNames.count(name)) continue;
        bool goldens = false;
        std::error_code inner;
        for (fs::directory_iterator g(it->path(), inner), gend; !inner && g != gend && !goldens; g.increment(inner)) {
            std::string ext = g->path().extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
            goldens = ext == extension || g->path().filename() == kGoldenManifestName;
        }
        if (goldens) orphans.push_back(it->path().string());
    }
    std::sort(orphans.begin(), orphans.end());
    return orphans;
}

base::Result<UpdateChoice> parseUpdateWords(const std::string& words) {
    UpdateChoice choice;
    for (std::size_t start = 0; !words.empty() && start <= words.size();) {
        const std::size_t comma = std::min(words.find(',', start), words.size());
        const std::string word = words.substr(start, comma - start);
        start = comma + 1;
        const auto mode = word == "missing" ? UpdateMode::Missing
                          : word == "changed" ? UpdateMode::Changed
                          : word == "all"     ? UpdateMode::All
                                              : UpdateMode::None;
        if (word == "obsolete" || word == "all") choice.removeObsolete = true;
        if (mode == UpdateMode::None && word != "obsolete")
            return base::Error::badInput("expected missing, changed, all or obsolete (two joined by a comma), found \"" + shown(words) +
                                         "\"");
        if (mode != UpdateMode::None && choice.mode != UpdateMode::None && mode != choice.mode)
            return base::Error::badInput("give one of missing, changed and all, found \"" + shown(words) + "\"");
        if (mode != UpdateMode::None) choice.mode = mode;
    }
    return choice;
}

std::string acceptCommand(const std::vector<std::string>& files, const AcceptFacts& facts, const std::string& updateOption) {
    using base::shellPathWord;
    using base::shellWord;
    std::string command = "versor check";
    for (const std::string& f : files) command += " " + shellPathWord(shown(f));
    command += facts.suite ? " --golden-root " + shellPathWord(shown(facts.golden)) : " --golden " + shellPathWord(shown(facts.golden));
    if (facts.pattern != "frame_####.png") command += " " + shellWord("--pattern=" + shown(facts.pattern));
    for (const std::string& dir : facts.allowRead) command += " --allow-read " + shellPathWord(shown(dir));
    if (!facts.animation.empty()) command += " " + shellWord("--animation=" + shown(facts.animation));
    if (!facts.camera.empty()) command += " " + shellWord("--camera=" + shown(facts.camera));
    if (facts.fps) command += " --fps " + base::roundTripText(*facts.fps);  // the rate as given, to the last bit
    if (!facts.backend.empty()) command += " " + shellWord("--backend=" + shown(facts.backend));
    if (!facts.frames.empty()) command += " " + shellWord("--frames=" + shown(facts.frames));
    return command + " " + updateOption;
}

std::string acceptFromReportCommand(const std::string& reportDirectory, const std::string& scene) {
    return "versor accept " + base::shellPathWord(reportDirectory) + (scene.empty() ? "" : " --scene " + base::shellWord(scene));
}

}  // namespace versor::regression

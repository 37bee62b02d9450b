#pragma once
// What a check of a suite of scenes needs beside the check of one: the scene
// files its arguments name, the golden folders whose scene is gone, the
// --update words, and the command that accepts what failed. Shared by
// `versor check` and Python's versor.check, so both read and write alike.
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/regression/golden_check.hpp"

namespace versor::regression {

/// Whether `path` names a file of a scene format versor reads (TOML, glTF,
/// GLB), whatever the case of its extension.
bool isSceneFile(const std::filesystem::path& path);

struct SceneSuite {
    std::vector<std::string> scenes;
    /// versor listed the scenes itself (a folder or a glob was given), so the
    /// suite is the whole of it and a golden folder without a scene is obsolete.
    bool enumerated = false;
};

/// The scene files named by the arguments: a folder gives its scene files
/// (every format versor reads, any case), a glob its matches (folders among
/// them skipped with a note on stdout), both sorted; anything else is taken
/// as a file. Fails (bad input: the arguments are the user's to fix, a
/// folder that cannot be listed too) when a folder holds no scene or a glob
/// matches nothing.
base::Result<SceneSuite> expandScenes(const std::vector<std::string>& arguments);

/// Golden folders under `root` (folders holding a golden manifest or files
/// with the pattern's extension) whose name is no scene's of the suite.
std::vector<std::string> goldenFoldersWithoutScene(const std::filesystem::path& root, const std::set<std::string>& sceneNames,
                                                   const std::string& extension);

/// What `--update` asks for.
struct UpdateChoice {
    UpdateMode mode = UpdateMode::None;
    bool removeObsolete = false;  ///< obsolete, or all
};

/// `--update`'s words: missing, changed, all or obsolete, two joined by a
/// comma (missing,obsolete); empty: none. Bad input naming what was found.
base::Result<UpdateChoice> parseUpdateWords(const std::string& words);

/// What the command that accepts a check's frames repeats of the check.
struct AcceptFacts {
    bool suite = false;            ///< --golden-root, else --golden
    std::string golden;            ///< the folder given to either
    std::string pattern = "frame_####.png";
    std::vector<std::string> allowRead;
    std::string animation, camera;
    std::optional<double> fps;
    std::string backend, frames;   ///< as given; empty: not given
};

/// The `versor check` command that accepts the frames of `files` as they are
/// drawn now, with the same goldens, pattern, inputs and backend as the
/// check, and `updateOption` ("--update changed,obsolete").
std::string acceptCommand(const std::vector<std::string>& files, const AcceptFacts& facts, const std::string& updateOption);

/// The command that accepts what a check with `--report DIR` kept: of the
/// scene `scene`, or of every failing scene when `scene` is empty. Nothing is
/// drawn again.
std::string acceptFromReportCommand(const std::string& reportDirectory, const std::string& scene);

}  // namespace versor::regression

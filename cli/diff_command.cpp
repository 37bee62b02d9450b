// versor diff A B: compare two images.
#include <csignal>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "tolerance_options.hpp"
#include "versor/regression/image_compare.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"

namespace versor::cli {

namespace {
namespace fs = std::filesystem;

// Why `-o path` cannot be written, found before any work, or nothing.
std::optional<std::string> outputProblem(const std::string& path) {
    const std::string extension = fs::path(path).extension().string();
    if (extension.size() < 2) return "has no file extension to choose the image format (e.g. .png)";
    if (const base::Status writable = image::canWrite(extension, false); !writable) return writable.error().message;
    const fs::path folder = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return "the folder " + folder.string() + " does not exist";
    return std::nullopt;
}
}  // namespace

Command addDiffCommand(CLI::App& app) {
    struct Options {
        std::string reference, actual, output;
        regression::ToleranceOverrides tolerances;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("diff", "Compare two images; exit 0 when they match within the tolerances");
    cmd->add_option("reference", o->reference, "The reference (golden) image")->required();
    cmd->add_option("actual", o->actual, "The image to compare with it")->required();
    cmd->add_option("-o,--output", o->output,
                    "Write a difference image here: a heat map of the errors (violet 1 level, yellow 64+) over the reference in grey");
    addToleranceOptions(*cmd, o->tolerances);
    return {cmd, [o]() {
        for (const std::string& path : {o->reference, o->actual}) {
            std::error_code ec;
            if (fs::symlink_status(path, ec).type() == fs::file_type::not_found) {
                std::cerr << "versor diff: " << path << ": no such file\n";
                return int(kBadInput);
            }
        }
        if (!o->output.empty())
            if (const auto problem = outputProblem(o->output)) {
                std::cerr << "versor diff: -o " << o->output << ": " << *problem << "\n";
                return int(kBadInput);
            }
        const auto reference = image::readImageFile(o->reference, image::FinalSymlink::Follow, image::ImageContent::Pixels);
        if (!reference) {
            std::cerr << "versor diff: " << reference.error().message << "\n";
            return int(kBadInput);
        }
        const auto actual = image::readImageFile(o->actual, image::FinalSymlink::Follow, image::ImageContent::Pixels);
        if (!actual) {
            std::cerr << "versor diff: " << actual.error().message << "\n";
            return int(kBadInput);
        }
        const regression::Tolerances t = o->tolerances.over({});
        const regression::Comparison c = regression::compareImages(*reference, *actual, t);
        std::cout << o->actual << ": " << regression::describe(c, t) << "\n";
        // On lines of their own, for scripts: what the options asked to measure.
        if (t.antialiasing == scene::AntialiasingMode::Tolerate) std::cout << "antialiased " << c.antialiased << "\n";
        if (c.ssim) std::cout << "ssim " << base::significant(*c.ssim, 10) << "\n";
        if (!o->output.empty()) {
            if (c.verdict == regression::Verdict::Mismatch) {
                std::cout << "no difference image: the images are not comparable\n";
            } else {
                std::signal(SIGXFSZ, SIG_IGN);  // a file size limit fails the write (EFBIG), which is reported
                // outputProblem judged the request and the images are comparable, so a failure here is the
                // write's own: the system's, whatever its kind.
                if (const base::Status written = regression::writeDifferenceImage(*reference, *actual, o->output); !written) {
                    std::cerr << "versor diff: error: " << written.error().message << "\n";
                    return int(kSystemFailure);
                }
                std::cout << "difference image: " << o->output << "\n";
            }
        }
        return c.passed() ? int(kSuccess) : int(kDiffer);
    }};
}

}  // namespace versor::cli

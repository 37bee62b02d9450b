// versor diff A B: compare two images.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "tolerance_options.hpp"
#include "versor/regression/image_compare.hpp"

namespace versor::cli {

Command addDiffCommand(CLI::App& app) {
    struct Options {
        std::string reference, actual, output;
        regression::ToleranceOverrides tolerances;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("diff", "Compare two images; exit 0 when they match within the tolerances");
    cmd->add_option("reference", o->reference, "The reference (golden) image")->required();
    cmd->add_option("actual", o->actual, "The image to compare with it")->required();
    cmd->add_option("-o,--output", o->output, "Write a difference image here");
    addToleranceOptions(*cmd, o->tolerances);
    return [o]() {
        for (const std::string& path : {o->reference, o->actual}) {
            std::error_code ec;
            if (std::filesystem::symlink_status(path, ec).type() == std::filesystem::file_type::not_found) {
                std::cerr << "versor diff: " << path << ": no such file\n";
                return int(kBadInput);
            }
        }
        const regression::Tolerances t = o->tolerances.over({});
        const regression::Comparison c = regression::compareFiles(o->reference, o->actual, t);
        if (c.verdict == regression::Verdict::Unreadable) {
            std::cerr << "versor diff: " << c.message << "\n";
            return int(kBadInput);
        }
        std::cout << o->actual << ": " << regression::describe(c, t) << "\n";
        if (!o->output.empty() && c.verdict != regression::Verdict::Mismatch) {
            if (auto error = regression::writeDifferenceImage(o->reference, o->actual, o->output)) {
                std::cerr << "versor diff: error: " << *error << "\n";
                return int(kSystemFailure);
            }
            std::cout << "difference image: " << o->output << "\n";
        }
        return c.passed() ? int(kSuccess) : int(kDiffer);
    };
}

}  // namespace versor::cli

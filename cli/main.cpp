// versor: the command line. Each subcommand lives in its own file.
#include <exception>
#include <iostream>
#include <new>

#include "commands.hpp"

int main(int argc, char** argv) {
    using namespace versor::cli;
    CLI::App app{"versor: headless renderer for rotation animations"};
    app.set_version_flag("--version", std::string("versor ") + VERSOR_VERSION);
    app.require_subcommand(0, 1);
    app.footer("Exit status: 0 success; 1 images differ or a frame has no golden, an obsolete or unrecorded one (check, diff), or frames are\n"
               "missing, corrupt or stale (verify); 2 bad input (a scene, an option, a golden that is no image, a scene beyond --policy);\n"
               "3 a failure of the system (GL, the image library, the disk); 130 interrupted.");
    std::vector<std::pair<CLI::App*, Command>> commands;
    // Each factory adds one subcommand to the app: the newest one is its.
    const auto add = [&](Command (*factory)(CLI::App&)) {
        Command run = factory(app);
        commands.emplace_back(app.get_subcommands([](const CLI::App*) { return true; }).back(), std::move(run));
    };
    add(addRenderCommand);
    add(addValidateCommand);
    add(addSampleCommand);
    add(addCheckCommand);
    add(addDiffCommand);
    add(addPlotCommand);
    add(addSheetCommand);
    add(addExportCommand);
    add(addVerifyCommand);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // Usage errors are bad input (2); --help and --version exit 0.
        const int status = app.exit(e);
        return status == 0 ? kSuccess : kBadInput;
    }
    const char* name = "versor";
    try {
        for (auto& [subcommand, run] : commands)
            if (subcommand->parsed()) {
                name = subcommand->get_name().c_str();
                return run();
            }
    } catch (const std::bad_alloc&) {
        std::cerr << "versor " << name << ": error: out of memory; the scene or image asks for more than this machine has\n";
        return kSystemFailure;
    } catch (const std::exception& e) {
        std::cerr << "versor " << name << ": error: " << e.what() << "\n";
        return kSystemFailure;
    }
    std::cout << app.help();
    return kSuccess;
}

// versor: the command line. Each subcommand lives in its own file.
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>

#include "commands.hpp"

int main(int argc, char** argv) {
    using namespace versor::cli;
    CLI::App app{"versor: headless renderer for rotation animations"};
    app.set_version_flag("--version", std::string("versor ") + VERSOR_VERSION);
    app.require_subcommand(0, 1);
    app.footer("Exit status: 0 success; 1 images differ or a frame has no golden, an obsolete or unrecorded one (check, diff, report merge), or\n"
               "frames are missing, corrupt or stale (verify); 2 bad input (a scene, an option, a golden that is no image, a scene beyond --policy);\n"
               "3 a failure of the system (GL, the image library, the disk); 4 a bug in versor (please report it); 130 interrupted.");
    const std::vector<Command> commands{addRenderCommand(app), addValidateCommand(app), addSampleCommand(app),
                                        addCheckCommand(app),  addDiffCommand(app),     addPlotCommand(app),
                                        addSheetCommand(app),  addExportCommand(app),   addVerifyCommand(app),
                                        addAcceptCommand(app), addReportCommand(app)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // Usage errors are bad input (2); --help and --version exit 0.
        const int status = app.exit(e);
        return status == 0 ? kSuccess : kBadInput;
    }
    const char* name = "versor";
    try {
        for (const Command& command : commands)
            if (command.subcommand->parsed()) {
                name = command.subcommand->get_name().c_str();
                return command.run();
            }
    } catch (const std::logic_error& e) {
        // versor::ContractViolation and its kin: what versor's own code
        // promised itself did not hold. No input may cause it.
        std::cerr << "versor " << name << ": internal error (a bug in versor " << VERSOR_VERSION << "): " << e.what()
                  << "\nPlease report it with the command and the files it read.\n";
        return kBug;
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

// versor: the command line. Parses arguments and hands each subcommand to its module.
#include <CLI/CLI.hpp>
#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"versor: headless renderer for rotation animations"};
    app.set_version_flag("--version", std::string("versor ") + VERSOR_VERSION);
    app.require_subcommand(0, 1);
    bool demo = false;
    CLI::App* render = app.add_subcommand("render", "Render a scene to a PNG frame sequence");
    render->add_flag("--demo", demo, "Render the built-in demo scene");
    CLI11_PARSE(app, argc, argv);
    if (app.got_subcommand(render)) {
        std::cout << "versor render: the renderer is not built yet; it will render the built-in demo to out/demo/\n";
        return 0;
    }
    std::cout << app.help();
    return 0;
}

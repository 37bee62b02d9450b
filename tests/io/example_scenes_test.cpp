// Every scene in scenes/ loads without errors or warnings.
#include <filesystem>

#include "scene_test_support.hpp"

TEST_CASE("every example scene validates cleanly") {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(VERSOR_SCENES_DIR)) {
        if (entry.path().extension() != ".toml") continue;
        ++count;
        const auto r = versor::io::loadSceneFile(entry.path().string());
        INFO(entry.path().string());
        INFO(versor::test::messages(r));
        CHECK(r.scene);
        CHECK(r.diagnostics.all().empty());
    }
    CHECK(count >= 4);
}

// Uses each installed versor library once: prints a line only versor's code can make.
#include <iostream>

#include "versor/quat/quaternion.hpp"
#include "versor/regression/tolerances.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/io/scene_loader.hpp"

int main() {
    const versor::Quatd i = versor::Quatd::fromWxyz(0, 1, 0, 0);
    const versor::Quatd minusOne = i * i;  // i² = −1
    auto loaded = versor::io::loadSceneText("[output]\nframes = 7\n[[object]]\nname = \"c\"\nmesh = \"cube\"\n", "inline.toml");
    if (!loaded.scene) return 1;
    const versor::regression::Tolerances tolerances;
    std::cout << "i*i.w=" << minusOne.w() << " frames=" << loaded.scene->output.frameCount
              << " hash=" << versor::base::hashBytes("versor").size() << " fail=" << (tolerances.fail > 0) << "\n";
    return 0;
}

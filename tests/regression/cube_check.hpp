#pragma once
// What the golden tests share: a cube turning about +Y over four frames,
// seen from a fixed camera (an automatic one would follow each scene's
// bounds), and the request that checks it at a size of the test's own.
#include <filesystem>
#include <string>

#include "versor/regression/golden_check.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"

namespace versor::test {

/// The cube at `width`x`height`, 4 samples, turned to `degrees` by 0.3 s.
inline std::string cubeScene(double degrees, int width, int height) {
    return "[output]\nsize = [" + std::to_string(width) + ", " + std::to_string(height) +
           "]\nfps = 10\nframes = 4\nsamples = 4\n"
           "[camera]\nposition = [3, 2.5, 4]\ntarget = [0, 0, 0]\n"
           "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.8, 0.5, 0.3]\n"
           "[[object.keys]]\ntime = 0\naxis = [0, 1, 0]\nangle = 0\n"
           "[[object.keys]]\ntime = 0.3\naxis = [0, 1, 0]\nangle = " +
           std::to_string(degrees) + "\n";
}

/// Checking that cube against the goldens in `golden`.
inline regression::CheckRequest cubeCheckRequest(const std::filesystem::path& golden, int width, int height,
                                                 regression::UpdateMode update) {
    regression::CheckRequest r;
    r.goldenDirectory = golden.string();
    r.update = update;
    std::string error;
    r.render.pattern = sequence::FramePattern::parse("frame_####.png").value();
    r.render.size = {width, height, 4};
    r.render.jobs = 2;
    r.render.software = "versor test";
    return r;
}

}  // namespace versor::test

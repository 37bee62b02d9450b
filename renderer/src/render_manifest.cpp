// A render's manifest: `versor render`'s and the Python module's alike.
#include <filesystem>

#include "versor/render/render_job.hpp"

namespace versor::render {

base::Status writeRenderManifest(const RenderRequest& request, const RenderReport& report, const ManifestFacts& facts) {
    sequence::Manifest manifest;
    manifest.scene = facts.scene;
    manifest.stamp = report.stamp.text();
    manifest.options = {request.size.width, request.size.height, request.size.samples, request.pattern.extension()};
    manifest.channels = report.channels;
    manifest.pattern = facts.pattern;
    manifest.frameCount = facts.frameCount;
    manifest.shard = facts.shard;
    manifest.sequence = sequence::rangesOfFrames(facts.sequence);
    manifest.frames = sequence::rangesOfFrames(request.frames);
    manifest.files = report.files;
    const auto path = std::filesystem::path(request.outputDirectory) / sequence::manifestFileName(facts.shard);
    if (const auto earlier = sequence::readManifest(path)) sequence::mergeEarlier(*earlier, manifest);
    return sequence::writeManifest(request.outputDirectory, manifest);
}

}  // namespace versor::render

#pragma once
// Frames on their way out of the GL: a ring of pixel-pack buffers, each with
// a fence. start() queues the copy of a finished frame and returns at once,
// so the next frame is drawn while the GL (a GPU behind EGL) finishes the
// copy; finish() waits for the oldest copy and hands its pixels over.
#include <array>
#include <cstddef>
#include <cstdint>

#include "gl_objects.hpp"

namespace versor::render {

class ReadbackRing {
public:
    static constexpr int kSlots = 2;

    /// Buffers for frames of width x height pixels of `channels` bytes:
    /// 4 (RGBA8) or 3 (RGB8, for frames whose files hold no alpha).
    ReadbackRing(const GlFunctions& gl, int width, int height, int channels);

    /// Queues the copy of `framebuffer`'s colour. Contract: a slot is free
    /// (fewer than kSlots frames waiting).
    void start(GLuint framebuffer);
    /// Waits for the oldest queued copy and writes its bottom-up rows into
    /// `pixels` (width * height * channels bytes). Contract: a frame is waiting.
    void finish(std::uint8_t* pixels);

    int waiting() const { return waiting_; }

private:
    const GlFunctions& gl_;
    int width_, height_;
    GLenum format_;
    std::size_t bytes_;
    std::array<GlBuffer, kSlots> buffers_;
    std::array<GlFence, kSlots> fences_;
    int oldest_ = 0, waiting_ = 0;
};

}  // namespace versor::render

#include "readback_ring.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "versor/base/errors.hpp"

namespace versor::render {

ReadbackRing::ReadbackRing(const GlFunctions& gl, int width, int height, int channels)
    : gl_(gl),
      width_(width),
      height_(height),
      format_(channels == 4 ? GL_RGBA : GL_RGB),
      bytes_(std::size_t(width) * std::size_t(height) * std::size_t(channels)) {
    if (channels != 3 && channels != 4)
        throw std::logic_error("ReadbackRing: " + std::to_string(channels) + " channels, not 3 or 4");
    for (GlBuffer& buffer : buffers_) {
        buffer = GlBuffer(gl);
        gl.BindBuffer(GL_PIXEL_PACK_BUFFER, buffer.id());
        gl.BufferData(GL_PIXEL_PACK_BUFFER, GLsizeiptr(bytes_), nullptr, GL_STREAM_READ);
    }
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);  // RGB rows of any width, tightly packed
    gl.check("making the read-back buffers");
}

void ReadbackRing::start(GLuint framebuffer) {
    if (waiting_ >= kSlots) throw std::logic_error("ReadbackRing::start(): every pixel buffer holds an unread frame");
    const int slot = (oldest_ + waiting_) % kSlots;
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[std::size_t(slot)].id());
    // Rows come out bottom-up, as GL numbers them, whichever backend made
    // the context: versor only ever reads its own framebuffer objects.
    gl_.ReadPixels(0, 0, width_, height_, format_, GL_UNSIGNED_BYTE, nullptr);
    gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    fences_[std::size_t(slot)] = GlFence(gl_, gl_.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0));
    gl_.Flush();
    ++waiting_;
    gl_.check("starting to read a frame back");
}

void ReadbackRing::finish(std::uint8_t* pixels) {
    if (waiting_ == 0) throw std::logic_error("ReadbackRing::finish(): no frame has been drawn");
    const auto slot = std::size_t(oldest_);
    const GLenum waited = gl_.ClientWaitSync(fences_[slot].get(), GL_SYNC_FLUSH_COMMANDS_BIT, ~GLuint64(0));
    fences_[slot].reset();
    oldest_ = (oldest_ + 1) % kSlots;
    --waiting_;
    if (waited == GL_WAIT_FAILED) throw base::SystemFailure("the GL failed while finishing a frame");
    gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[slot].id());
    const void* mapped = gl_.MapBufferRange(GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(bytes_), GL_MAP_READ_BIT);
    if (!mapped) {
        gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        throw base::SystemFailure("the GL could not map a frame's pixel buffer");
    }
    std::memcpy(pixels, mapped, bytes_);
    gl_.UnmapBuffer(GL_PIXEL_PACK_BUFFER);
    gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl_.check("reading a frame back");
}

}  // namespace versor::render

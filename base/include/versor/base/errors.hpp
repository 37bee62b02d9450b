#pragma once
// The two ways a render fails. SystemFailure is a failure of the system
// (the GL backend, OpenGL, OpenImageIO, the disk): exit status 3. UnsupportedRequest
// is input the machine cannot honour (more samples than the GL offers, a
// frame larger than its buffers, an image format nobody writes): exit 2.
#include <stdexcept>

namespace versor::base {

class SystemFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class UnsupportedRequest : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The request's frame pattern names a format that cannot be written (with alpha).
class UnsupportedFormat : public UnsupportedRequest {
public:
    using UnsupportedRequest::UnsupportedRequest;
};

}  // namespace versor::base

// A PNG's chunks are checked against the file's size before libpng sees
// them: a chunk that claims more bytes than the file holds is refused, so
// no declared length can make the decoder allocate beyond the file.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "versor/image/image_file.hpp"
#include "text_checks.hpp"
#include "result_checks.hpp"

using namespace versor::image;

namespace {
std::string goldenBytes() {
    std::ifstream in(std::string(VERSOR_GOLDEN_DIR) + "/demo/frame_0000.png", std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}
}  // namespace

TEST_CASE("a chunk that declares more bytes than the PNG holds is refused before decoding") {
    const std::string whole = goldenBytes();
    REQUIRE(whole.size() > 100);
    std::string error;
    CHECK(decodeImageFile(whole, "golden.png", ImageContent::Header).ok());
    // Cut inside the image data: the chunk holding the cut runs past the end.
    error = versor::test::failureOf(decodeImageFile(whole.substr(0, whole.size() / 2), "cut.png", ImageContent::Header));
    CHECK(error.find("cannot read cut.png: its chunk ") == 0);
    CHECK_CONTAINS(error, "more than the file holds (it is truncated or corrupt)");
    // The fuzzers' find: 41 bytes whose tEXt chunk claims 1.7 GiB (libpng allocated and cleared all of it).
    std::string claim = whole.substr(0, 33);  // signature and IHDR
    claim += std::string("\x66\x69\x66\x15", 4) + "tEXt" + "abcd";
    error = versor::test::failureOf(decodeImageFile(claim, "claim.png", ImageContent::Header));
    CHECK(error == "cannot read claim.png: its chunk 1 declares 1718183445 bytes, more than the file holds (it is truncated or corrupt)");
    error = versor::test::failureOf(decodeImageFile("not a png at all", "x.png", ImageContent::Header));
    CHECK(error == "cannot read x.png: it does not begin with the PNG signature");
}

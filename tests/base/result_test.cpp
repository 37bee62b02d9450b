// base::Result: a value or an Error of a kind, read only after it is tested;
// and the file functions of base/ saying each failure with its kind.
#include <doctest/doctest.h>

#include <fstream>
#include <memory>
#include <string>
#include <type_traits>

#include "test_files.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/result.hpp"
#include "versor/base/safe_files.hpp"

using namespace versor;
using base::Error;
using base::Result;
using base::Status;
namespace fs = std::filesystem;

// A failure is never read as a success by accident: nothing converts a
// Result to its value or to bool without being asked.
static_assert(!std::is_convertible_v<Result<int>, int>);
static_assert(!std::is_convertible_v<Result<int>, bool>);
static_assert(std::is_constructible_v<bool, Result<int>>);  // `if (result)` and `!result` still read
static_assert(!std::is_convertible_v<Status, bool>);
static_assert(!std::is_convertible_v<Result<std::string>, std::string>);
static_assert(std::is_convertible_v<Error, Result<int>> && std::is_convertible_v<int, Result<int>>);

TEST_CASE("a Result holds its value, and reading its error is a bug in versor") {
    Result<std::string> r = std::string("frame");
    REQUIRE(r.ok());
    CHECK(bool(r));
    CHECK(r.value() == "frame");
    CHECK(*r == "frame");
    CHECK(r->size() == 5);
    CHECK_THROWS_AS(r.error(), base::BadResultAccess);
    // A logic_error: cli/main.cpp turns it into exit status 4 and asks for a report.
    CHECK_THROWS_AS(r.error(), std::logic_error);
}

TEST_CASE("a Result holds an error of its kind, and reading its value throws with the message") {
    const Result<int> bad = Error::badInput("frames.png has 12 bytes; at most 8 are read");
    REQUIRE_FALSE(bad.ok());
    CHECK_FALSE(bool(bad));
    CHECK(bad.error().kind == Error::Kind::BadInput);
    CHECK(bad.error().isBadInput());
    CHECK(bad.error().message == "frames.png has 12 bytes; at most 8 are read");
    CHECK_THROWS_WITH_AS(bad.value(), "Result::value() on a failure: frames.png has 12 bytes; at most 8 are read",
                         base::BadResultAccess);
    const Result<int> system = Error::system("cannot read x: Input/output error");
    CHECK(system.error().kind == Error::Kind::System);
    CHECK_FALSE(system.error().isBadInput());
}

TEST_CASE("the kinds map to the exit statuses of the README: 2 for bad input, 3 for the system") {
    CHECK(base::exitStatusOf(Error::Kind::BadInput) == 2);
    CHECK(base::exitStatusOf(Error::Kind::System) == 3);
}

TEST_CASE("a Status is a success by default, or one error") {
    const Status done;
    CHECK(done.ok());
    CHECK_NOTHROW(done.value());
    CHECK_THROWS_AS(done.error(), base::BadResultAccess);
    const Status failed = Error::system("cannot write out.png: No space left on device");
    CHECK_FALSE(failed.ok());
    CHECK(failed.error().message == "cannot write out.png: No space left on device");
    CHECK_THROWS_AS(failed.value(), base::BadResultAccess);
    CHECK(base::failureMessage(done) == std::nullopt);
    CHECK(base::failureMessage(failed) == std::optional<std::string>("cannot write out.png: No space left on device"));
}

TEST_CASE("a Result of a move-only value gives it up when moved from") {
    Result<std::unique_ptr<int>> r = std::make_unique<int>(7);
    REQUIRE(r);
    std::unique_ptr<int> taken = std::move(r).value();
    REQUIRE(taken);
    CHECK(*taken == 7);
    Result<std::unique_ptr<int>> failed = Error::badInput("no");
    const Error moved = std::move(failed).error();
    CHECK(moved.message == "no");
}

TEST_CASE("readWholeFile: a missing file, a folder or too many bytes is bad input, and a file is read whole") {
    const fs::path dir = test::scratchDirectory("result-read-whole-file");
    std::ofstream(dir / "eight.txt") << "12345678";
    const Result<std::string> read = base::readWholeFile(dir / "eight.txt", 8);
    REQUIRE(read);
    CHECK(*read == "12345678");

    const Result<std::string> tooLarge = base::readWholeFile(dir / "eight.txt", 7);
    REQUIRE_FALSE(tooLarge);
    CHECK(tooLarge.error().kind == Error::Kind::BadInput);
    CHECK(tooLarge.error().message == (dir / "eight.txt").string() + " has 8 bytes; at most 7 are read");

    const Result<std::string> missing = base::readWholeFile(dir / "none.txt", 8);
    REQUIRE_FALSE(missing);
    CHECK(missing.error().kind == Error::Kind::BadInput);
    CHECK(missing.error().message == "cannot open " + (dir / "none.txt").string() + ": No such file or directory");

    fs::create_directories(dir / "folder");
    const Result<std::string> folder = base::readWholeFile(dir / "folder", 8);
    REQUIRE_FALSE(folder);
    CHECK(folder.error().kind == Error::Kind::BadInput);
    CHECK(folder.error().message == (dir / "folder").string() + " is a folder, not a file");

    const Result<std::string> device = base::readWholeFile("/dev/null", 8);
    REQUIRE_FALSE(device);
    CHECK(device.error().kind == Error::Kind::BadInput);
    CHECK_CONTAINS(device.error().message, "is not a regular file");
}

TEST_CASE("InputFile reads in pieces to the end, and hashFile hashes what hashBytes would") {
    const fs::path dir = test::scratchDirectory("result-input-file");
    const std::string bytes = "one two three four five";
    std::ofstream(dir / "data.txt") << bytes;
    Result<base::InputFile> file = base::InputFile::open(dir / "data.txt");
    REQUIRE(file);
    CHECK(file->size() == bytes.size());
    std::string back;
    char buffer[5];
    for (;;) {
        const Result<std::size_t> n = file->read(buffer, sizeof buffer);
        REQUIRE(n);
        if (*n == 0) break;
        CHECK(*n <= sizeof buffer);
        back.append(buffer, *n);
    }
    CHECK(back == bytes);

    const Result<std::string> hash = base::hashFile(dir / "data.txt");
    REQUIRE(hash);
    CHECK(*hash == base::hashBytes(bytes));
    const Result<std::string> none = base::hashFile(dir / "none.txt");
    REQUIRE_FALSE(none);
    CHECK(none.error().kind == Error::Kind::BadInput);
    CHECK_CONTAINS(none.error().message, "none.txt");
}

TEST_CASE("ReadPolicy: a folder that is not there, or a file outside the allowed ones, is bad input") {
    const fs::path dir = test::scratchDirectory("result-read-policy");
    fs::create_directories(dir / "scene");
    std::ofstream(dir / "scene" / "mesh.obj") << "v 0 0 0\n";
    std::ofstream(dir / "outside.obj") << "v 0 0 0\n";
    base::ReadPolicy policy;
    const Status missing = policy.allow(dir / "no-such-folder");
    REQUIRE_FALSE(missing);
    CHECK(missing.error().kind == Error::Kind::BadInput);
    CHECK(missing.error().message.find("cannot allow reading from " + (dir / "no-such-folder").string() + ": ") == 0);
    const Status notFolder = policy.allow(dir / "outside.obj");
    REQUIRE_FALSE(notFolder);
    CHECK(notFolder.error().message == "cannot allow reading from " + (dir / "outside.obj").string() + ": not a folder");
    REQUIRE(policy.allow(dir / "scene"));

    const Result<fs::path> inside = policy.resolve(dir / "scene", "mesh.obj");
    REQUIRE(inside);
    CHECK(*inside == fs::canonical(dir / "scene" / "mesh.obj"));
    CHECK(policy.resolvedFiles() == std::vector<fs::path>{*inside});

    const Result<fs::path> outside = policy.resolve(dir / "scene", "../outside.obj");
    REQUIRE_FALSE(outside);
    CHECK(outside.error().kind == Error::Kind::BadInput);
    CHECK_CONTAINS(outside.error().message, "pass --allow-read DIR to allow another folder");
    const Result<fs::path> empty = policy.resolve(dir / "scene", "");
    REQUIRE_FALSE(empty);
    CHECK(empty.error().message == "the path is empty");
    CHECK(policy.resolvedFiles().size() == 1);  // failures are not recorded
}

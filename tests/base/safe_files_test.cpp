// Writing files so that a reader never sees half of one: replacing in place,
// refusing to follow what was planted, temporary names shards cannot share,
// and private scratch folders.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "test_files.hpp"
#include "text_checks.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/safe_files.hpp"

using namespace versor;
namespace fs = std::filesystem;
using versor::test::bytesOf;
using versor::test::listing;
using versor::test::scratchDirectory;

TEST_CASE("replaceFile over a folder fails with the reason and leaves the folder and no temporary file") {
    const fs::path dir = scratchDirectory("replace-folder");
    fs::create_directories(dir / "frame.png" / "inside");
    const base::Status written = base::replaceFile(dir / "frame.png", "bytes");
    REQUIRE_FALSE(written.ok());
    CHECK(written.error().kind == base::Error::Kind::System);
    CHECK_CONTAINS(written.error().message, "frame.png: ");
    CHECK_CONTAINS(written.error().message, "directory");  // the system's reason: "Is a directory"
    CHECK(fs::is_directory(dir / "frame.png" / "inside"));
    CHECK(listing(dir) == std::vector<std::string>{"frame.png"});
    // A folder that does not exist names the path and the reason too.
    const base::Status missing = base::replaceFile(dir / "no-such" / "frame.png", "bytes");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().message.find("cannot write ") == 0);
    CHECK_CONTAINS(missing.error().message, "No such file or directory");
}

TEST_CASE("prepareOutputFolder: a file is the user's mistake, a folder that cannot be made a failure of the system") {
    const fs::path dir = scratchDirectory("prepare-folder");
    std::ofstream(dir / "a-file") << "x";
    const base::Status file = base::prepareOutputFolder(dir / "a-file", "output folder");
    REQUIRE_FALSE(file.ok());
    CHECK(file.error().kind == base::Error::Kind::BadInput);
    CHECK(file.error().message == "the output folder " + (dir / "a-file").string() + " is a file, not a folder");
    fs::create_symlink(dir / "nothing", dir / "dangling");
    const base::Status dangling = base::prepareOutputFolder(dir / "dangling", "golden folder");
    REQUIRE_FALSE(dangling.ok());
    CHECK(dangling.error().kind == base::Error::Kind::BadInput);
    CHECK(dangling.error().message.find("the golden folder") == 0);
    const base::Status under = base::prepareOutputFolder(dir / "a-file" / "frames", "output folder");
    REQUIRE_FALSE(under.ok());
    CHECK(under.error().kind == base::Error::Kind::System);
    CHECK(under.error().message.find("cannot create the output folder") == 0);
    CHECK_CONTAINS(under.error().message, "Not a directory");
    CHECK(base::prepareOutputFolder(dir / "new" / "deeper", "output folder").ok());
    CHECK(fs::is_directory(dir / "new" / "deeper"));
    CHECK(listing(dir / "new" / "deeper").empty());  // the probe is gone
}

TEST_CASE("makeScratchFolder makes a new private folder each time, and names TMPDIR when it is unusable") {
    const auto a = base::makeScratchFolder("versor-test"), b = base::makeScratchFolder("versor-test");
    REQUIRE(a);
    REQUIRE(b);
    CHECK(*a != *b);
    CHECK((fs::status(*a).permissions() & fs::perms::all) == fs::perms::owner_all);
    fs::remove(*a);
    fs::remove(*b);
    const char* saved = std::getenv("TMPDIR");
    const std::string previous = saved ? saved : "";
    ::setenv("TMPDIR", "/nonexistent/versor-tmp", 1);
    const auto none = base::makeScratchFolder("versor-test");
    if (saved) ::setenv("TMPDIR", previous.c_str(), 1);
    else ::unsetenv("TMPDIR");
    REQUIRE_FALSE(none.ok());
    CHECK(none.error().kind == base::Error::Kind::System);
    CHECK_CONTAINS(none.error().message, "TMPDIR=/nonexistent/versor-tmp is unusable");
}

TEST_CASE("temporary names hold the final name, the host and the process, so shards on several hosts never share one") {
    char host[256] = {};
    REQUIRE(::gethostname(host, sizeof host - 1) == 0);
    std::string shortHost(host);
    shortHost = shortHost.substr(0, shortHost.find('.'));
    const std::string prefix = base::temporaryNamePrefix("frame_0042.png");
    CHECK(prefix.rfind(".versor-frame_0042.png.", 0) == 0);
    CHECK_CONTAINS(prefix, "." + shortHost + ".");
    CHECK_CONTAINS(prefix, "." + std::to_string(::getpid()) + ".");
    CHECK(base::temporaryNamePrefix(std::string(300, 'x')).size() < 200);  // a long name is cut to fit a file name
}

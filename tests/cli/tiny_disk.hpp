#pragma once
// A small tmpfs mounted for one test, to fill a disk for real. Mounting needs
// root (CAP_SYS_ADMIN), which `make test` and versor's CI have; the test
// fails, with the reason, where it is missing.
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

namespace versor::test {

class TinyDisk {
public:
    /// Mounts a tmpfs of `kibibytes` on `folder`, made afresh.
    TinyDisk(const std::filesystem::path& folder, int kibibytes) : folder_(folder) {
        ::umount2(folder.c_str(), MNT_DETACH);  // one left mounted by a run that crashed
        std::error_code ec;
        std::filesystem::remove_all(folder, ec);
        std::filesystem::create_directories(folder, ec);
        const std::string options = "size=" + std::to_string(kibibytes) + "k,mode=0755";
        mounted_ = ::mount("tmpfs", folder.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) == 0;
        if (!mounted_) error_ = std::string("mounting a tmpfs needs root: ") + std::strerror(errno);
    }
    ~TinyDisk() {
        if (mounted_) ::umount2(folder_.c_str(), MNT_DETACH);
    }
    TinyDisk(const TinyDisk&) = delete;
    TinyDisk& operator=(const TinyDisk&) = delete;

    bool mounted() const { return mounted_; }
    const std::string& error() const { return error_; }

private:
    std::filesystem::path folder_;
    bool mounted_ = false;
    std::string error_;
};

}  // namespace versor::test

// imageLibrary() for the versor command: the table comes from its plugin,
// versor-imaging.so, opened with dlopen from beside the command
// (../<libdir>/versor/ from the folder the executable is in: the same in the
// build tree and in an installation), so that commands that write no image
// never load OpenImageIO and its libraries. Built without the plugin
// (VERSOR_IMAGE_PLUGIN_BUILT 0), it never looks for one and says why.
#include <dlfcn.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <future>
#include <mutex>
#include <system_error>

#include "versor/image/image_plugin.hpp"
#include "versor/image/image_library.hpp"
#include "versor/base/errors.hpp"

namespace versor::image {

namespace {
struct Loaded {
    const ImageLibrary* table = nullptr;
    std::string error;  ///< why there is no table
};

#if VERSOR_IMAGE_PLUGIN_BUILT
std::string pluginPath() {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::filesystem::path folder = ec ? std::filesystem::path(".") : self.parent_path();
    return (folder / VERSOR_IMAGE_PLUGIN_FROM_BINDIR).lexically_normal().string();
}
#endif

Loaded load() {
#if !VERSOR_IMAGE_PLUGIN_BUILT
    // Configured with VERSOR_WITH_OIIO=OFF (make demo): there is no plugin to
    // look for, and saying that it is missing would send the user to reinstall.
    return {nullptr, "this versor was built without its image plugin (OpenImageIO): PNG works; every other image "
                     "format, the text of plots and contact sheets and GIF previews need it (build versor with "
                     "-DVERSOR_WITH_OIIO=ON, or install the Debian package versor)"};
#else
    const std::string path = pluginPath();
    const std::string reinstall = "; it is part of versor: install versor again (Debian package versor), or build "
                                  "it (the versor_imaging_plugin target)";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return {nullptr, "the image library plugin " + path + " is missing" + reinstall};
    // RTLD_LOCAL: OpenImageIO's thousands of symbols stay out of the
    // command's namespace, and the plugin's own copies of versor's helpers
    // never stand in for the command's.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        return {nullptr, "cannot load the image library plugin " + path + ": " + (why ? why : "dlopen failed") +
                             " (OpenImageIO comes from the Debian package " VERSOR_OIIO_PACKAGE ")"};
    }
    using Entry = const detail::PluginEntry* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, detail::kPluginSymbol));
    if (!entry) return {nullptr, "the image library plugin " + path + " has no " + detail::kPluginSymbol + reinstall};
    const detail::PluginEntry* e = entry();
    if (!e || !e->version || std::strcmp(e->version, VERSOR_VERSION) != 0 || e->tableBytes != sizeof(ImageLibrary) || !e->table)
        return {nullptr, "the image library plugin " + path + " belongs to another version of versor (" +
                             (e && e->version ? e->version : "unknown") + ", this is " VERSOR_VERSION ")" + reinstall};
    return {e->table, ""};  // never closed: its functions are used until the process ends
#endif
}

struct State {
    std::mutex mutex;
    std::shared_future<Loaded> loading;
    std::atomic<const ImageLibrary*> ready{nullptr};
};

State& state() {
    static State s;
    return s;
}

// Starts the load once; the caller holds the state's mutex.
void start(State& s) {
    if (s.loading.valid()) return;
    try {
        s.loading = std::async(std::launch::async, load).share();
    } catch (const std::system_error&) {  // no thread to be had: load here and now
        std::promise<Loaded> now;
        now.set_value(load());
        s.loading = now.get_future().share();
    }
}
}  // namespace

void startLoadingImageLibrary() {
    State& s = state();
    const std::lock_guard lock(s.mutex);
    start(s);
}

const ImageLibrary& imageLibrary() {
    State& s = state();
    if (const ImageLibrary* table = s.ready.load(std::memory_order_acquire)) return *table;
    std::shared_future<Loaded> loading;
    {
        const std::lock_guard lock(s.mutex);
        start(s);
        loading = s.loading;
    }
    const Loaded& loaded = loading.get();
    if (!loaded.table) throw base::SystemFailure(loaded.error);
    s.ready.store(loaded.table, std::memory_order_release);
    return *loaded.table;
}

}  // namespace versor::image

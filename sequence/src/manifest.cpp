#include "versor/sequence/manifest.hpp"

#include "versor/sequence/frame_pattern.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <regex>
#include <string_view>

#include "versor/base/content_hash.hpp"
#include "versor/image/image_file.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/limits.hpp"

namespace versor::sequence {

namespace {
using Json = nlohmann::json;
constexpr int kFormat = 1;
constexpr int kMaxDepth = 8;  // a manifest nests three levels; more is not one

// A value of the manifest that is not what versor writes.
struct WrongValue {
    std::string where, what;
};

[[noreturn]] void wrong(const std::string& where, const std::string& what) { throw WrongValue{where, what}; }

std::string kindOf(const Json& j) {
    switch (j.type()) {
        case Json::value_t::null: return "null";
        case Json::value_t::object: return "an object";
        case Json::value_t::array: return "an array";
        case Json::value_t::string: return "a string";
        case Json::value_t::boolean: return "a boolean";
        case Json::value_t::number_float: return "a fractional number";
        default: return "a number";
    }
}

const Json& field(const Json& object, const std::string& key, const std::string& where) {
    const auto it = object.find(key);
    if (it == object.end()) wrong(where, "missing field \"" + key + "\"");
    return *it;
}

std::string stringAt(const Json& object, const std::string& key, const std::string& where) {
    const Json& v = field(object, key, where);
    if (!v.is_string()) wrong(where + key, "expected a string, found " + kindOf(v));
    return v.get<std::string>();
}

std::int64_t integerAt(const Json& object, const std::string& key, const std::string& where, std::int64_t low, std::int64_t high) {
    const Json& v = field(object, key, where);
    if (!v.is_number_integer()) wrong(where + key, "expected a whole number, found " + kindOf(v));
    const std::int64_t n = v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(INT64_MAX) ? -1 : v.get<std::int64_t>();
    if (n < low || n > high) wrong(where + key, "expected " + std::to_string(low) + " to " + std::to_string(high) + ", found " + v.dump());
    return n;
}

std::vector<sequence::FrameRange> framesAt(const Json& object, const std::string& key, const std::string& where) {
    const std::string text = stringAt(object, key, where);
    const auto frames = sequence::selectFrameRanges(text, base::Limits::maxFrames);
    if (!frames) wrong(where + key, "expected a frame list such as \"0-99\": " + frames.error().message);
    if (text.empty()) return {};  // selectFrameList reads "" as every frame; a manifest's "" is none
    return *frames;
}

// Whether the key keys[depth] names a field versor reads, the keys above it
// saying where it is: the top level, options, shard, or an entry of files.
bool isKnownField(std::size_t depth, const std::vector<std::string>& keys) {
    const auto among = [&](std::initializer_list<std::string_view> names) {
        return std::find(names.begin(), names.end(), keys[depth]) != names.end();
    };
    if (depth == 1)
        return among({"versor_manifest", "scene", "stamp", "options", "pattern", "frame_count", "shard", "sequence", "frames", "files"});
    if (depth == 2 && keys[1] == "options") return among({"width", "height", "samples", "format", "channels"});
    if (depth == 2 && keys[1] == "shard") return among({"index", "count"});
    if (depth == 3 && keys[1] == "files") return among({"frame", "file", "bytes", "hash"});
    return false;
}

// 1-based line and column of byte `offset` in `text`.
std::pair<std::size_t, std::size_t> lineAndColumn(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') ++line, column = 1;
        else ++column;
    }
    return {line, column};
}

Manifest fromJson(const Json& root) {
    if (!root.is_object()) wrong("", "expected a JSON object, found " + kindOf(root));
    Manifest m;
    if (integerAt(root, "versor_manifest", "", 0, INT32_MAX) != kFormat)
        wrong("versor_manifest", "this versor reads manifests of format " + std::to_string(kFormat));
    m.scene = stringAt(root, "scene", "");
    m.stamp = stringAt(root, "stamp", "");
    if (!RenderStamp::parse(m.stamp)) wrong("stamp", "expected a render stamp \"versor-stamp/1 scene=... gl=...\"");
    const Json& options = field(root, "options", "");
    if (!options.is_object()) wrong("options", "expected an object, found " + kindOf(options));
    m.options.width = int(integerAt(options, "width", "options.", 1, base::Limits::maxSide));
    m.options.height = int(integerAt(options, "height", "options.", 1, base::Limits::maxSide));
    m.options.samples = int(integerAt(options, "samples", "options.", 1, base::Limits::maxSamples));
    m.options.format = stringAt(options, "format", "options.");
    m.channels = int(integerAt(options, "channels", "options.", 3, 4));
    m.pattern = stringAt(root, "pattern", "");
    const auto pattern = FramePattern::parse(m.pattern);
    if (!pattern) wrong("pattern", pattern.error().message);
    if (pattern->extension() != m.options.format) wrong("options.format", "expected the pattern's extension " + pattern->extension());
    if (root.contains("frame_count")) m.frameCount = integerAt(root, "frame_count", "", 1, base::Limits::maxFrames);
    const Json& shard = field(root, "shard", "");
    if (!shard.is_object()) wrong("shard", "expected an object, found " + kindOf(shard));
    m.shard.count = std::size_t(integerAt(shard, "count", "shard.", 1, 1'000'000));
    m.shard.index = std::size_t(integerAt(shard, "index", "shard.", 0, std::int64_t(m.shard.count) - 1));
    m.sequence = framesAt(root, "sequence", "");
    m.frames = framesAt(root, "frames", "");
    if (m.frameCount > 0 && !m.sequence.empty() && m.sequence.back().last >= m.frameCount)
        wrong("sequence", "a frame beyond the scene's " + std::to_string(m.frameCount) + " frames (frame_count)");
    const Json& files = field(root, "files", "");
    if (!files.is_array()) wrong("files", "expected an array, found " + kindOf(files));
    if (std::int64_t(files.size()) > sequence::framesInRanges(m.frames)) wrong("files", "more files than the manifest's frames");
    for (std::size_t i = 0; i < files.size(); ++i) {
        const std::string where = "files[" + std::to_string(i) + "].";
        const Json& f = files[i];
        if (!f.is_object()) wrong("files[" + std::to_string(i) + "]", "expected an object, found " + kindOf(f));
        FrameRecord r;
        r.frame = integerAt(f, "frame", where, 0, base::Limits::maxFrames - 1);
        if (!sequence::rangesContain(m.frames, r.frame)) wrong(where + "frame", "a frame not in the manifest's frames");
        if (!m.files.empty() && r.frame <= m.files.back().frame) wrong(where + "frame", "expected frames in increasing order");
        r.fileName = stringAt(f, "file", where);
        if (r.fileName != pattern->fileName(r.frame)) wrong(where + "file", "expected " + pattern->fileName(r.frame) + ", the pattern's name for the frame");
        r.bytes = std::uint64_t(integerAt(f, "bytes", where, 1, std::int64_t(image::kMaxImageFileBytes)));
        r.hash = stringAt(f, "hash", where);
        if (!base::isHashText(r.hash)) wrong(where + "hash", "expected 32 lower-case hex digits");
        m.files.push_back(std::move(r));
    }
    return m;
}
}  // namespace

std::string manifestFileName(sequence::Shard shard) {
    return "versor-manifest-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json";
}

bool isManifestFileName(const std::string& name) {
    static const std::regex form("versor-manifest-(0|[1-9][0-9]{0,6})-of-([1-9][0-9]{0,6})\\.json");
    return std::regex_match(name, form);
}

std::string manifestText(const Manifest& m) {
    nlohmann::ordered_json root = nlohmann::ordered_json::object();  // fields in the order a reader wants them
    root["versor_manifest"] = kFormat;
    // The scene's path is only for people reading the file: made printable, valid UTF-8.
    root["scene"] = base::printable(m.scene, 4096);
    root["stamp"] = m.stamp;
    root["options"] = {{"width", m.options.width}, {"height", m.options.height}, {"samples", m.options.samples},
                       {"format", m.options.format}, {"channels", m.channels}};
    root["pattern"] = m.pattern;
    if (m.frameCount > 0) root["frame_count"] = m.frameCount;
    root["shard"] = {{"index", m.shard.index}, {"count", m.shard.count}};
    root["sequence"] = sequence::rangeListText(m.sequence);
    root["frames"] = sequence::rangeListText(m.frames);
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const FrameRecord& r : m.files)
        files.push_back({{"frame", r.frame}, {"file", r.fileName}, {"bytes", r.bytes}, {"hash", r.hash}});
    root["files"] = std::move(files);
    // One frame a line: small, and readable with grep.
    std::string text = "{\n";
    bool first = true;
    for (const auto& [key, value] : root.items()) {
        if (key == "files") continue;
        text += std::string(first ? "" : ",\n") + "  " + Json(key).dump() + ": " + value.dump();
        first = false;
    }
    text += ",\n  \"files\": [";
    for (std::size_t i = 0; i < root["files"].size(); ++i) text += std::string(i ? ",\n" : "\n") + "    " + root["files"][i].dump();
    text += root["files"].empty() ? "]\n}\n" : "\n  ]\n}\n";
    return text;
}

void mergeEarlier(const Manifest& earlier, Manifest& now) {
    if (earlier.stamp != now.stamp || earlier.pattern != now.pattern || earlier.options.text() != now.options.text() ||
        earlier.channels != now.channels)
        return;
    now.sequence = sequence::uniteRanges(now.sequence, earlier.sequence);
    now.frames = sequence::uniteRanges(now.frames, earlier.frames);
    // This run's record of a frame wins; the earlier one stands for the frames it did not touch.
    std::vector<FrameRecord> files = now.files;
    for (const FrameRecord& r : earlier.files)
        if (!std::binary_search(now.files.begin(), now.files.end(), r,
                                [](const FrameRecord& a, const FrameRecord& b) { return a.frame < b.frame; }))
            files.push_back(r);
    std::sort(files.begin(), files.end(), [](const FrameRecord& a, const FrameRecord& b) { return a.frame < b.frame; });
    now.files = std::move(files);
}

base::Status writeManifest(const std::filesystem::path& folder, const Manifest& manifest) {
    return base::replaceFile(folder / manifestFileName(manifest.shard), manifestText(manifest));
}

base::Result<Manifest> parseManifest(std::string_view text, const std::string& path) {
    const std::string shown = base::printable(path, 4096);
    Json root;
    try {
        // Nesting is bounded while parsing, before a deep document is built,
        // and only the fields versor reads are kept: an unknown field, or the
        // elements of an array where versor reads a single value, is parsed
        // and dropped, so memory follows what versor uses, not the file's size.
        std::vector<std::string> keys(kMaxDepth + 2);  // keys[d]: the key most recently read at depth d
        std::vector<char> kinds(kMaxDepth + 2);        // kinds[d]: 'o' or 'a', the container at depth d
        const Json::parser_callback_t keep = [&](int level, Json::parse_event_t event, Json& parsed) {
            if (level > kMaxDepth) throw WrongValue{"", "nested more than " + std::to_string(kMaxDepth) + " levels deep"};
            const auto d = std::size_t(level);
            using E = Json::parse_event_t;
            if (event == E::key) {
                keys[d] = parsed.get<std::string>();
                return isKnownField(d, keys);
            }
            if (event == E::object_end || event == E::array_end) return true;
            // A value or a container starting at depth d; its parent is at d - 1.
            if (event == E::object_start || event == E::array_start) kinds[d] = event == E::object_start ? 'o' : 'a';
            return d == 0 || kinds[d - 1] == 'o' || (d == 2 && keys[1] == "files");
        };
        root = Json::parse(text.begin(), text.end(), keep);
    } catch (const Json::parse_error& e) {
        // e.byte is the 1-based offset of the last character the parser read: the end of the token it refused.
        const auto [line, column] = lineAndColumn(text, e.byte > 0 ? e.byte - 1 : 0);
        std::string what = e.what();
        const auto colon = what.rfind(": ");
        what = colon == std::string::npos ? what : what.substr(colon + 2);
        return base::Error::badInput(shown + ":" + std::to_string(line) + ":" + std::to_string(column) + ": not a versor manifest: " +
                                     base::printable(what, 300));
    } catch (const Json::exception& e) {  // a number beyond a double (1e999): the parser names it, not where
        std::string what = e.what();
        const auto bracket = what.find("] ");
        what = bracket == std::string::npos ? what : what.substr(bracket + 2);
        return base::Error::badInput(shown + ": not a versor manifest: " + base::printable(what, 300));
    } catch (const WrongValue& w) {
        return base::Error::badInput(shown + ": not a versor manifest: " + w.what);
    }
    try {
        return fromJson(root);
    } catch (const WrongValue& w) {
        return base::Error::badInput(shown + ": " + (w.where.empty() ? "" : w.where + ": ") + w.what);
    }
}

base::Result<Manifest> readManifest(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec)))
        return base::Error::badInput(base::printable(path.string(), 4096) + " is a symlink; versor reads only the file itself there");
    auto text = base::readWholeFile(path, kMaxManifestBytes);
    if (!text) return std::move(text).error();
    return parseManifest(*text, path.string());
}

}  // namespace versor::sequence

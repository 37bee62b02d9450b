// report.json: writing it, and reading it back as hostile input.
#include "versor/regression/report_record.hpp"

#include <simdjson.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "versor/base/file_access.hpp"
#include "versor/base/name_table.hpp"
#include "versor/base/number_text.hpp"
#include "versor/base/text_escaping.hpp"

namespace versor::regression {

namespace fs = std::filesystem;

namespace {
constexpr std::string_view kFormat = "versor-report/1";

// ---- writing ----

std::string jsonString(std::string_view s) { return "\"" + base::jsonEscaped(s) + "\""; }

// A double that reads back as itself; JSON has no infinity or NaN, so those
// (a comparison of an image holding them) are the strings "inf", "-inf", "nan".
std::string number(double v) {
    if (std::isnan(v)) return "\"nan\"";
    if (std::isinf(v)) return v > 0 ? "\"inf\"" : "\"-inf\"";
    return base::roundTripText(v);
}

std::string stringArray(const std::vector<std::string>& items) {
    std::string out = "[";
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + jsonString(items[i]);
    return out + "]";
}

// `path` relative to the report folder; "" when it is not in it (or empty).
std::string inFolder(const std::string& path, const fs::path& directory) {
    if (path.empty()) return "";
    const fs::path relative = fs::path(path).lexically_relative(directory);
    if (relative.empty() || relative.is_absolute() || *relative.begin() == "..") return "";
    return relative.generic_string();
}

const char* verdictName(Verdict v) {
    switch (v) {
        case Verdict::Exact: return "exact";
        case Verdict::Pass: return "pass";
        case Verdict::Fail: return "fail";
        case Verdict::Mismatch: return "mismatch";
        case Verdict::Unreadable: return "unreadable";
    }
    return "unreadable";
}

std::string environmentJson(const Environment& e) {
    return "{\"software\": " + jsonString(e.software) + ", \"gl_renderer\": " + jsonString(e.glRenderer) +
           ", \"gl_version\": " + jsonString(e.glVersion) + ", \"gl_backend\": " + jsonString(e.glBackend) + "}";
}

// ---- reading ----

// A problem at a byte of the record, thrown to the parser's top.
struct Bad {
    const char* at;  ///< null: where simdjson stopped
    std::string what;
};

using simdjson::ondemand::array;
using simdjson::ondemand::json_type;
using simdjson::ondemand::object;
using simdjson::ondemand::value;

const char* whereOf(value& v) {
    const char* at = nullptr;
    return v.current_location().get(at) == simdjson::SUCCESS ? at : nullptr;
}

std::string text(value& v, std::string_view what) {
    const char* at = whereOf(v);
    std::string_view s;
    if (v.get_string().get(s) != simdjson::SUCCESS) throw Bad{at, "expected " + std::string(what) + ", a string"};
    return std::string(s);
}

double real(value& v, std::string_view what) {
    const char* at = whereOf(v);
    json_type type;
    if (v.type().get(type) == simdjson::SUCCESS && type == json_type::string) {
        const std::string s = text(v, what);
        if (s == "inf") return std::numeric_limits<double>::infinity();
        if (s == "-inf") return -std::numeric_limits<double>::infinity();
        if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
        throw Bad{at, "expected " + std::string(what) + ", a number (or \"inf\", \"-inf\", \"nan\")"};
    }
    double d = 0;
    if (v.get_double().get(d) != simdjson::SUCCESS) throw Bad{at, "expected " + std::string(what) + ", a number"};
    return d;
}

std::int64_t whole(value& v, std::string_view what, std::int64_t low, std::int64_t high) {
    const char* at = whereOf(v);
    std::int64_t i = 0;
    if (v.get_int64().get(i) != simdjson::SUCCESS || i < low || i > high)
        throw Bad{at, "expected " + std::string(what) + ", a whole number from " + std::to_string(low) + " to " + std::to_string(high)};
    return i;
}

// One of a name table's names.
template <class Enum, std::size_t N>
Enum named(value& v, std::string_view what, const base::NameTable<Enum, N>& table) {
    const char* at = whereOf(v);
    if (const auto found = base::parseIn(table, text(v, what))) return *found;
    throw Bad{at, "expected " + std::string(what) + ", " + base::listIn(table, "\"")};
}

bool flag(value& v, std::string_view what) {
    const char* at = whereOf(v);
    bool b = false;
    if (v.get_bool().get(b) != simdjson::SUCCESS) throw Bad{at, "expected " + std::string(what) + ", true or false"};
    return b;
}

std::string hashText(value& v, std::string_view what) {
    const char* at = whereOf(v);
    std::string s = text(v, what);
    if (!s.empty() && (s.size() != 32 || !std::all_of(s.begin(), s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); })))
        throw Bad{at, "expected " + std::string(what) + ", 32 hex digits or \"\""};
    return s;
}

template <class Each>
void forEachItem(value& v, std::string_view what, Each each) {
    const char* at = whereOf(v);
    array items;
    if (v.get_array().get(items) != simdjson::SUCCESS) throw Bad{at, "expected " + std::string(what) + ", an array"};
    for (auto item : items) {
        value element;
        if (item.get(element) != simdjson::SUCCESS) throw Bad{nullptr, "expected an item of " + std::string(what)};
        each(element);
    }
}

std::vector<std::string> texts(value& v, std::string_view what) {
    std::vector<std::string> out;
    forEachItem(v, what, [&](value& item) { out.push_back(text(item, std::string("an item of ") + std::string(what))); });
    return out;
}

// Calls field(key, value) for each field of the object `v`, in order; a key
// twice is refused, and so is a key `field` does not know (it returns false).
template <class Field>
void forEachField(value& v, std::string_view what, Field field) {
    const char* at = whereOf(v);
    object fields;
    if (v.get_object().get(fields) != simdjson::SUCCESS) throw Bad{at, "expected " + std::string(what) + ", an object"};
    std::set<std::string, std::less<>> seen;
    for (auto f : fields) {
        std::string_view key;
        if (f.unescaped_key().get(key) != simdjson::SUCCESS) throw Bad{nullptr, "expected a field (\"key\": value) of " + std::string(what) + ", or its end"};
        value inner;
        if (f.value().get(inner) != simdjson::SUCCESS) throw Bad{nullptr, "expected the value of \"" + std::string(key) + "\""};
        const char* keyAt = whereOf(inner);
        if (!seen.insert(std::string(key)).second) throw Bad{keyAt, "\"" + std::string(key) + "\" appears twice in " + std::string(what)};
        if (!field(std::string(key), inner))
            throw Bad{keyAt, "unknown field \"" + base::printable(key) + "\" in " + std::string(what)};
    }
}

Environment environmentFrom(value& v) {
    Environment e;
    forEachField(v, "an environment", [&](const std::string& key, value& x) {
        if (key == "software") e.software = base::printable(text(x, key));
        else if (key == "gl_renderer") e.glRenderer = base::printable(text(x, key));
        else if (key == "gl_version") e.glVersion = base::printable(text(x, key));
        else if (key == "gl_backend") e.glBackend = base::printable(text(x, key));
        else return false;
        return true;
    });
    return e;
}

// A path into the report folder, joined to it: relative, each part a plain
// name, so a hostile record cannot point out of the folder.
std::string inside(value& v, std::string_view what, const fs::path& directory) {
    const char* at = whereOf(v);
    const std::string relative = text(v, what);
    if (relative.empty()) return "";
    const fs::path p(relative);
    bool plain = !p.is_absolute();
    for (const fs::path& part : p) plain = plain && isPlainName(part.string());
    if (!plain || relative.back() == '/')
        throw Bad{at, "expected " + std::string(what) + ", a path inside the report folder (relative, no \"..\")"};
    return (directory / p).string();
}

Comparison comparisonFrom(value& v) {
    Comparison c;
    constexpr std::int64_t kBig = std::int64_t(1) << 53;
    forEachField(v, "a comparison", [&](const std::string& key, value& x) {
        if (key == "verdict") {
            const char* at = whereOf(x);
            const std::string name = text(x, key);
            const Verdict all[] = {Verdict::Exact, Verdict::Pass, Verdict::Fail, Verdict::Mismatch, Verdict::Unreadable};
            const auto it = std::find_if(std::begin(all), std::end(all), [&](Verdict d) { return name == verdictName(d); });
            if (it == std::end(all)) throw Bad{at, "expected verdict, one of exact, pass, fail, mismatch, unreadable"};
            c.verdict = *it;
        } else if (key == "message") c.message = text(x, key);
        else if (key == "width") c.width = int(whole(x, key, 0, 1 << 30));
        else if (key == "height") c.height = int(whole(x, key, 0, 1 << 30));
        else if (key == "channels") c.channels = int(whole(x, key, 0, 64));
        else if (key == "max_error") c.maxError = real(x, key);
        else if (key == "mean_error") c.meanError = real(x, key);
        else if (key == "max_x") c.maxX = int(whole(x, key, 0, 1 << 30));
        else if (key == "max_y") c.maxY = int(whole(x, key, 0, 1 << 30));
        else if (key == "max_channel") c.maxChannel = int(whole(x, key, 0, 64));
        else if (key == "differing") c.differing = whole(x, key, 0, kBig);
        else if (key == "differing_percent") c.differingPercent = real(x, key);
        else if (key == "compared") c.compared = whole(x, key, 0, kBig);
        else if (key == "ignored") c.ignored = whole(x, key, 0, kBig);
        else if (key == "ignored_differing") c.ignoredDiffering = whole(x, key, 0, kBig);
        else if (key == "antialiased") c.antialiased = whole(x, key, 0, kBig);
        else if (key == "ssim") {
            bool null = false;
            if (x.is_null().get(null) == simdjson::SUCCESS && null) c.ssim.reset();
            else c.ssim = real(x, key);
        } else if (key == "ssim_worst") c.ssimWorst = real(x, key);
        else if (key == "ssim_worst_x") c.ssimWorstX = int(whole(x, key, 0, 1 << 30));
        else if (key == "ssim_worst_y") c.ssimWorstY = int(whole(x, key, 0, 1 << 30));
        else return false;
        return true;
    });
    return c;
}

void frameFrom(value& v, const fs::path& directory, SceneRecord& scene) {
    FrameCheck f;
    FrameRecord r;
    bool hasFrame = false, hasName = false;
    const char* at = whereOf(v);
    forEachField(v, "a frame", [&](const std::string& key, value& x) {
        if (key == "frame") f.frame = whole(x, key, 0, std::int64_t(1) << 40), hasFrame = true;
        else if (key == "file_name") {
            const char* nameAt = whereOf(x);
            f.fileName = text(x, key);
            if (!isPlainName(f.fileName)) throw Bad{nameAt, "expected file_name, a file name (no '/', not \".\" or \"..\")"};
            hasName = true;
        } else if (key == "golden") f.goldenPath = text(x, key);
        else if (key == "actual") f.actualPath = inside(x, key, directory);
        else if (key == "diff") f.diffPath = inside(x, key, directory);
        else if (key == "golden_missing") f.goldenMissing = flag(x, key);
        else if (key == "record_problem") f.recordProblem = text(x, key);
        else if (key == "updated") f.updated = flag(x, key);
        else if (key == "seconds") f.seconds = real(x, key);
        else if (key == "golden_hash") r.goldenHash = hashText(x, key);
        else if (key == "actual_hash") r.actualHash = hashText(x, key);
        else if (key == "golden_environment") f.goldenEnvironment = environmentFrom(x);
        else if (key == "comparison") f.comparison = comparisonFrom(x);
        else return false;
        return true;
    });
    if (!hasFrame || !hasName) throw Bad{at, "expected a frame with \"frame\" and \"file_name\""};
    scene.check.outcome.frames.push_back(std::move(f));
    scene.frames.push_back(std::move(r));
}

Tolerances tolerancesFrom(value& v) {
    Tolerances t;
    forEachField(v, "tolerances", [&](const std::string& key, value& x) {
        for (const scene::CheckMetric m : scene::kAllCheckMetrics)
            if (key == scene::infoOf(m).key) {
                scene::fieldOf(t, m) = real(x, key);
                return true;
            }
        if (key == "antialiasing") t.antialiasing = named(x, key, scene::kAntialiasingModes);
        else if (key == "metric") t.metric = named(x, key, scene::kCompareMetrics);
        else return false;
        return true;
    });
    return t;
}

SceneRecord sceneFrom(value& v, const fs::path& directory) {
    SceneRecord s;
    SceneCheck& c = s.check;
    const char* at = whereOf(v);
    bool hasName = false;
    forEachField(v, "a scene", [&](const std::string& key, value& x) {
        if (key == "order") s.order = std::size_t(whole(x, key, 0, std::int64_t(1) << 40));
        else if (key == "name") {
            const char* nameAt = whereOf(x);
            c.name = text(x, key);
            if (!isPlainName(c.name)) throw Bad{nameAt, "expected name, a scene's name (no '/', not \".\" or \"..\")"};
            hasName = true;
        } else if (key == "file") c.file = text(x, key);
        else if (key == "problem") c.problem = text(x, key);
        else if (key == "line") c.line = std::uint32_t(whole(x, key, 1, std::numeric_limits<std::uint32_t>::max()));
        else if (key == "orphan_folder") c.orphanFolder = flag(x, key);
        else if (key == "accept_command") c.acceptCommand = text(x, key);
        else if (key == "sheet") c.sheetPath = inside(x, key, directory);
        else if (key == "tolerances") c.tolerances = tolerancesFrom(x);
        else if (key == "golden_folder") s.goldenFolder = text(x, key);
        else if (key == "scene_hash") s.sceneHash = hashText(x, key);
        else if (key == "stamp") s.stamp = text(x, key);
        else if (key == "sequence_length") c.outcome.sequenceLength = whole(x, key, 0, std::int64_t(1) << 40);
        else if (key == "environment") c.outcome.environment = environmentFrom(x);
        else if (key == "written") c.outcome.written = texts(x, key);
        else if (key == "obsolete") c.outcome.obsolete = texts(x, key);
        else if (key == "obsolete_names") {
            const char* namesAt = whereOf(x);
            s.obsoleteNames = texts(x, key);
            for (const std::string& n : s.obsoleteNames)
                if (!isPlainName(n)) throw Bad{namesAt, "expected obsolete_names, file names (no '/', not \".\" or \"..\")"};
        } else if (key == "removed") c.outcome.removed = texts(x, key);
        else if (key == "obsolete_allowed") c.outcome.obsoleteAllowed = flag(x, key);
        else if (key == "record_problems") c.outcome.recordProblems = texts(x, key);
        else if (key == "manifest_written") c.outcome.manifestWritten = flag(x, key);
        else if (key == "frames") forEachItem(x, key, [&](value& frame) { frameFrom(frame, directory, s); });
        else return false;
        return true;
    });
    if (!hasName) throw Bad{at, "expected a scene with a \"name\""};
    return s;
}

// Line and column (1-based, in bytes) of `offset` in `text`.
std::pair<std::size_t, std::size_t> lineAndColumn(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    const std::size_t line = 1 + std::size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(offset), '\n'));
    const std::size_t lineStart = text.rfind('\n', offset == 0 ? std::string_view::npos : offset - 1);
    const std::size_t column = offset + 1 - (lineStart == std::string_view::npos || offset == 0 ? 0 : lineStart + 1);
    return {line, column};
}
}  // namespace

bool isPlainName(std::string_view name) {
    return !name.empty() && name != "." && name != ".." && name.find('/') == std::string_view::npos &&
           name.find('\0') == std::string_view::npos;
}

std::string reportRecordJson(const ReportRecord& r, const fs::path& directory) {
    std::ostringstream out;
    out << "{\n  \"format\": " << jsonString(kFormat) << ",\n  \"versor\": " << jsonString(r.versor) << ",\n  \"golden_root\": "
        << jsonString(r.goldenRoot) << ",\n  \"golden\": " << jsonString(r.golden) << ",\n  \"pattern\": " << jsonString(r.pattern)
        << ",\n  \"shard\": " << jsonString(r.shard) << ",\n  \"suite_size\": " << r.suiteSize << ",\n  \"allow_read\": "
        << stringArray(r.allowRead) << ",\n  \"animation\": " << jsonString(r.animation) << ",\n  \"camera\": " << jsonString(r.camera)
        << ",\n  \"fps\": " << (r.fps ? number(*r.fps) : "null") << ",\n  \"backend\": " << jsonString(r.backend)
        << ",\n  \"frames_option\": " << jsonString(r.framesOption) << ",\n  \"scenes\": [";
    for (std::size_t i = 0; i < r.scenes.size(); ++i) {
        const SceneRecord& s = r.scenes[i];
        const SceneCheck& c = s.check;
        const CheckOutcome& o = c.outcome;
        out << (i ? "," : "") << "\n    {\"order\": " << s.order << ", \"name\": " << jsonString(c.name) << ", \"file\": " << jsonString(c.file)
            << ", \"problem\": " << jsonString(c.problem) << ", \"line\": " << c.line
            << ", \"orphan_folder\": " << (c.orphanFolder ? "true" : "false") << ",\n     \"golden_folder\": " << jsonString(s.goldenFolder)
            << ", \"scene_hash\": " << jsonString(s.sceneHash) << ",\n     \"stamp\": " << jsonString(s.stamp)
            << ",\n     \"accept_command\": " << jsonString(c.acceptCommand) << ", \"sheet\": " << jsonString(inFolder(c.sheetPath, directory))
            << ",\n     \"tolerances\": {";
        for (const scene::CheckMetric m : scene::kAllCheckMetrics)
            out << (m == scene::kAllCheckMetrics.front() ? "" : ", ") << jsonString(scene::infoOf(m).key) << ": "
                << number(scene::fieldOf(c.tolerances, m));
        out << ", \"antialiasing\": " << jsonString(std::string(base::nameIn(scene::kAntialiasingModes, c.tolerances.antialiasing)))
            << ", \"metric\": " << jsonString(std::string(base::nameIn(scene::kCompareMetrics, c.tolerances.metric)));
        out << "},\n     \"sequence_length\": " << o.sequenceLength << ", \"environment\": " << environmentJson(o.environment)
            << ",\n     \"written\": " << stringArray(o.written) << ", \"obsolete\": " << stringArray(o.obsolete)
            << ", \"obsolete_names\": " << stringArray(s.obsoleteNames) << ", \"removed\": " << stringArray(o.removed)
            << ", \"obsolete_allowed\": " << (o.obsoleteAllowed ? "true" : "false") << ",\n     \"record_problems\": "
            << stringArray(o.recordProblems) << ", \"manifest_written\": " << (o.manifestWritten ? "true" : "false")
            << ",\n     \"frames\": [";
        for (std::size_t k = 0; k < o.frames.size(); ++k) {
            const FrameCheck& f = o.frames[k];
            const FrameRecord none;
            const FrameRecord& fr = k < s.frames.size() ? s.frames[k] : none;
            const Comparison& m = f.comparison;
            out << (k ? "," : "") << "\n      {\"frame\": " << f.frame << ", \"file_name\": " << jsonString(f.fileName)
                << ", \"golden\": " << jsonString(f.goldenPath) << ", \"actual\": " << jsonString(inFolder(f.actualPath, directory))
                << ", \"diff\": " << jsonString(inFolder(f.diffPath, directory)) << ", \"golden_missing\": " << (f.goldenMissing ? "true" : "false")
                << ", \"record_problem\": " << jsonString(f.recordProblem) << ", \"updated\": " << (f.updated ? "true" : "false") << ", \"seconds\": " << number(f.seconds)
                << ", \"golden_hash\": " << jsonString(fr.goldenHash) << ", \"actual_hash\": " << jsonString(fr.actualHash)
                << ", \"golden_environment\": " << environmentJson(f.goldenEnvironment) << ",\n       \"comparison\": {\"verdict\": \""
                << verdictName(m.verdict) << "\", \"message\": " << jsonString(m.message) << ", \"width\": " << m.width
                << ", \"height\": " << m.height << ", \"channels\": " << m.channels << ", \"max_error\": " << number(m.maxError)
                << ", \"mean_error\": " << number(m.meanError) << ", \"max_x\": " << m.maxX << ", \"max_y\": " << m.maxY
                << ", \"max_channel\": " << m.maxChannel << ", \"differing\": " << m.differing
                << ", \"differing_percent\": " << number(m.differingPercent) << ", \"compared\": " << m.compared
                << ", \"ignored\": " << m.ignored << ", \"ignored_differing\": " << m.ignoredDiffering << ", \"antialiased\": " << m.antialiased
                << ", \"ssim\": " << (m.ssim ? number(*m.ssim) : "null") << ", \"ssim_worst\": " << number(m.ssimWorst)
                << ", \"ssim_worst_x\": " << m.ssimWorstX << ", \"ssim_worst_y\": " << m.ssimWorstY << "}}";
        }
        out << "]}";
    }
    out << "\n  ]\n}\n";
    return out.str();
}

base::Result<ReportRecord> parseReportRecord(std::string_view input, const std::string& path, const fs::path& directory) {
    // simdjson reads past the end of its input: a padded copy.
    const simdjson::padded_string padded(input);
    const char* const begin = padded.data();
    simdjson::ondemand::parser parser(std::max<std::size_t>(input.size(), 64));
    simdjson::ondemand::document document;
    ReportRecord record;
    const auto fail = [&](const char* at, const std::string& what) {
        if (!at) {
            const char* here = nullptr;
            at = document.current_location().get(here) == simdjson::SUCCESS ? here : begin + input.size();
        }
        const auto [line, column] = lineAndColumn(input, std::size_t(std::max<std::ptrdiff_t>(0, at - begin)));
        return base::Error::badInput(base::printable(path, 4096) + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                                     what + " (a versor check report record)");
    };
    if (parser.iterate(padded).get(document) != simdjson::SUCCESS) return fail(begin, "expected JSON text");
    try {
        value top;
        if (document.get_value().get(top) != simdjson::SUCCESS) throw Bad{begin, "expected a JSON object"};
        bool hasFormat = false;
        forEachField(top, "the record", [&](const std::string& key, value& x) {
            if (key == "format") {
                const char* at = whereOf(x);
                if (text(x, key) != kFormat) throw Bad{at, "expected format \"" + std::string(kFormat) + "\""};
                hasFormat = true;
            } else if (key == "versor") record.versor = text(x, key);
            else if (key == "golden_root") record.goldenRoot = text(x, key);
            else if (key == "golden") record.golden = text(x, key);
            else if (key == "pattern") record.pattern = text(x, key);
            else if (key == "shard") record.shard = text(x, key);
            else if (key == "suite_size") record.suiteSize = std::size_t(whole(x, key, 0, std::int64_t(1) << 40));
            else if (key == "allow_read") record.allowRead = texts(x, key);
            else if (key == "animation") record.animation = text(x, key);
            else if (key == "camera") record.camera = text(x, key);
            else if (key == "backend") record.backend = text(x, key);
            else if (key == "frames_option") record.framesOption = text(x, key);
            else if (key == "fps") {
                bool null = false;
                if (x.is_null().get(null) == simdjson::SUCCESS && null) record.fps.reset();
                else record.fps = real(x, key);
            } else if (key == "scenes") forEachItem(x, key, [&](value& s) { record.scenes.push_back(sceneFrom(s, directory)); });
            else return false;
            return true;
        });
        if (!hasFormat) throw Bad{begin, "expected a \"format\" field"};
        // Anything after the object (current_location fails only at the end).
        const char* rest = nullptr;
        if (document.current_location().get(rest) == simdjson::SUCCESS) throw Bad{rest, "expected the end of the record after its object"};
    } catch (const Bad& bad) {
        return fail(bad.at, bad.what);
    }
    return record;
}

base::Result<ReportRecord> readReportRecord(const fs::path& directory) {
    const fs::path path = directory / kReportRecordName;
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (status.type() == fs::file_type::not_found)
        return base::Error::badInput(base::printable(path.string(), 4096) +
                                     ": no such file: is this the folder `versor check --report` wrote?");
    if (ec) return base::Error::system(base::printable(path.string(), 4096) + ": " + ec.message());
    if (status.type() != fs::file_type::regular)
        return base::Error::badInput(base::printable(path.string(), 4096) + " is not a regular file; versor reads only the file itself there");
    auto text = base::readWholeFile(path, kMaxReportRecordBytes);
    if (!text) return std::move(text).error();
    return parseReportRecord(*text, path.string(), directory);
}

}  // namespace versor::regression

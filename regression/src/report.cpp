// The HTML and JUnit reports of a check.
#include "versor/regression/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <filesystem>
#include <sstream>
#include <string_view>

#include "number_text.hpp"
#include "versor/scene/file_access.hpp"
#include "versor/render/image_file.hpp"
#include "versor/render/safe_files.hpp"
#include "versor/scene/file_access.hpp"

namespace versor::regression {

namespace {
// Text for HTML and XML 1.0, wherever it came from (a golden's metadata, a
// scene's name, a path): made visible (scene::printable), then markup
// characters as entities.
std::string escape(std::string_view s) {
    std::string out;
    for (const char c : scene::printable(s, std::string_view::npos)) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string base64(const std::string& bytes) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t v = 0;
        for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

/// The file as a data: URI, so the page needs nothing beside it; "" when it
/// cannot be read as a regular file (a symlink is not followed out of the folder).
std::string dataUri(const std::string& path) {
    std::string error;
    const auto bytes = scene::readWholeFile(path, render::kMaxImageFileBytes, error);
    return bytes ? "data:image/png;base64," + base64(*bytes) : "";
}

std::string statusOf(const FrameCheck& f) {
    if (f.goldenMissing) return f.updated ? "new golden" : "no golden";
    switch (f.comparison.verdict) {
        case Verdict::Exact: return "exact";
        case Verdict::Pass: return "pass";
        default: return f.updated ? "updated" : "fail";
    }
}

std::string cssClass(const FrameCheck& f) {
    if (f.passed()) return f.comparison.verdict == Verdict::Exact ? "exact" : "pass";
    return f.updated ? "updated" : "fail";
}


constexpr const char* kStyle = R"css(
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px; background: #f4f5f7; color: #1d2026; }
h1 { font-size: 22px; margin: 0 0 4px; }
.summary { margin: 0 0 16px; }
.note { background: #fff4d6; border-left: 4px solid #e0a800; padding: 8px 12px; margin: 0 0 16px; }
.strip { position: relative; height: 64px; background: #fff; border: 1px solid #d5d8de; margin-bottom: 6px; }
.strip a { position: absolute; bottom: 0; min-width: 6px; display: block; border-radius: 2px 2px 0 0; }
.strip a.exact { background: #2e9e5b; } .strip a.pass { background: #8cc56a; }
.strip a.fail { background: #d93b3b; } .strip a.updated { background: #6b7bd6; }
.strip a.first { outline: 3px solid #1d2026; outline-offset: 1px; }
.legend { font-size: 12px; color: #555; margin-bottom: 20px; }
section { background: #fff; border: 1px solid #d5d8de; border-radius: 6px; padding: 12px 16px; margin-bottom: 16px; }
section.fail { border-color: #d93b3b; } section h2 { font-size: 16px; margin: 0 0 6px; }
.badge { display: inline-block; padding: 1px 8px; border-radius: 10px; font-size: 12px; color: #fff; margin-left: 6px; }
.badge.exact { background: #2e9e5b; } .badge.pass { background: #8cc56a; } .badge.fail { background: #d93b3b; } .badge.updated { background: #6b7bd6; }
.figures { font-family: ui-monospace, monospace; font-size: 12px; color: #333; }
.images { display: flex; flex-wrap: wrap; gap: 12px; }
figure { margin: 0; } figcaption { font-size: 12px; color: #555; text-align: center; }
figure img { display: block; max-width: 290px; border: 1px solid #ccc; image-rendering: pixelated; }
.stack { position: relative; } .stack img.top { position: absolute; left: 0; top: 0; }
.controls { display: flex; gap: 8px; align-items: center; justify-content: center; margin-top: 4px; }
)css";

constexpr const char* kScript = R"js(
for (const flip of document.querySelectorAll('.flip')) {
  const top = flip.querySelector('img.top'), slider = flip.querySelector('input'), label = flip.querySelector('.which');
  const show = v => { top.style.opacity = v / 100; label.textContent = v >= 50 ? 'actual' : 'golden'; };
  slider.addEventListener('input', () => show(slider.value));
  flip.querySelector('button').addEventListener('click', () => { slider.value = slider.value >= 50 ? 0 : 100; show(slider.value); });
  show(slider.value);
}
)js";
}  // namespace

std::optional<std::string> writeReports(const std::string& directory, const std::string& sceneName,
                                        const CheckOutcome& outcome, const Tolerances& t) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(directory, ec);
    if (ec) return "cannot create the report folder " + scene::printable(directory, 4096) + ": " + ec.message();

    std::size_t exact = 0, pass = 0, fail = 0;
    const FrameCheck* firstFailure = nullptr;
    for (const FrameCheck& f : outcome.frames) {
        if (f.passed()) (f.comparison.verdict == Verdict::Exact ? exact : pass)++;
        else if (!f.updated) {
            ++fail;
            if (!firstFailure) firstFailure = &f;
        }
    }

    std::ostringstream html;
    html << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>versor check: " << escape(sceneName)
         << "</title><style>" << kStyle << "</style></head><body>\n";
    html << "<h1>versor check: " << escape(sceneName) << "</h1>\n<p class=\"summary\">" << outcome.frames.size()
         << " frames compared: " << exact << " exact, " << pass << " within tolerance, " << fail << " failing. Tolerances: fail "
         << detail::significant(t.fail, 4) << ", fail-percent " << detail::significant(t.failPercent, 3) << "%, hard-fail "
         << detail::significant(t.hardFail, 4) << ", mean-fail " << detail::significant(t.meanFail, 3) << ". This run: "
         << escape(outcome.environment.describe()) << ".</p>\n";
    if (const auto note = outcome.environmentNote()) html << "<p class=\"note\">" << escape(*note) << "</p>\n";
    // The error strip spans the whole sequence: each checked frame is a bar at
    // its place in time, as tall as its largest error is near the hard limit.
    html << "<div class=\"strip\" title=\"largest error per frame, over the whole sequence\">";
    const double length = double(std::max<std::int64_t>(outcome.sequenceLength, 1));
    for (const FrameCheck& f : outcome.frames) {
        const double failed = f.passed() || f.updated ? 0 : 1;
        const double h = std::max(failed * 60, std::min(100.0, 6 + 94 * f.comparison.maxError / t.hardFail));
        html << "<a href=\"#frame-" << f.frame << "\" class=\"" << cssClass(f) << (&f == firstFailure ? " first" : "")
             << "\" style=\"left:" << detail::significant(100 * double(f.frame) / length, 4) << "%;width:"
             << detail::significant(100 / length, 4) << "%;height:" << std::to_string(int(std::lround(h)))
             << "%\" title=\"frame " << f.frame << ": " << statusOf(f)
             << ", max error " << detail::significant(f.comparison.maxError, 4) << "\"></a>";
    }
    html << "</div>\n<p class=\"legend\">The strip is the whole sequence, frame 0 at the left and frame "
         << outcome.sequenceLength - 1 << " at the right; each checked frame is a bar, as tall as its largest error "
            "(full height at the hard limit). Green: exact or within tolerance; red: failing";
    if (firstFailure) html << "; the first failing frame, <a href=\"#frame-" << firstFailure->frame << "\">frame " << firstFailure->frame << "</a>, is outlined";
    html << ".</p>\n";

    for (const FrameCheck& f : outcome.frames) {
        html << "<section id=\"frame-" << f.frame << "\" class=\"" << cssClass(f) << "\"><h2>frame " << f.frame << " ("
             << escape(f.fileName) << ")<span class=\"badge " << cssClass(f) << "\">" << statusOf(f) << "</span></h2>\n";
        html << "<p class=\"figures\">" << escape(f.goldenMissing ? "no golden to compare with" : describe(f.comparison, t))
             << "</p>\n<div class=\"images\">";
        // A golden that is no image is not embedded: the page shows images only.
        const bool showGolden = !f.goldenMissing && f.comparison.verdict != Verdict::Unreadable;
        const std::string golden = showGolden ? dataUri(f.goldenPath) : "", actual = dataUri(f.actualPath);
        if (!golden.empty()) html << "<figure><img alt=\"golden\" src=\"" << golden << "\"><figcaption>golden</figcaption></figure>";
        html << "<figure><img alt=\"actual\" src=\"" << actual << "\"><figcaption>actual</figcaption></figure>";
        if (!f.diffPath.empty())
            html << "<figure><img alt=\"difference\" src=\"" << dataUri(f.diffPath)
                 << "\"><figcaption>difference, ×8 in red on the dimmed golden</figcaption></figure>";
        if (!golden.empty())
            html << "<figure class=\"flip\"><div class=\"stack\"><img alt=\"golden\" src=\"" << golden
                 << "\"><img class=\"top\" alt=\"actual\" src=\"" << actual
                 << "\"></div><div class=\"controls\">golden<input type=\"range\" min=\"0\" max=\"100\" value=\"100\">actual"
                    "<button type=\"button\">flip</button></div><figcaption>showing <span class=\"which\">actual</span></figcaption></figure>";
        html << "</div></section>\n";
    }
    html << "<script>" << kScript << "</script>\n</body></html>\n";

    const fs::path dir(directory);
    if (auto problem = render::replaceFile(dir / "index.html", html.str())) return problem;
    return render::replaceFile(dir / "junit.xml", junitXml(sceneName, outcome, t));
}

std::string junitXml(const std::string& sceneName, const CheckOutcome& outcome, const Tolerances& t) {
    std::size_t failures = 0;
    for (const FrameCheck& f : outcome.frames) failures += (f.passed() || f.updated) ? 0 : 1;
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"versor check\" tests=\"" << outcome.frames.size()
        << "\" failures=\"" << failures << "\">\n  <testsuite name=\"" << escape(sceneName) << "\" tests=\""
        << outcome.frames.size() << "\" failures=\"" << failures << "\">\n";
    for (const FrameCheck& f : outcome.frames) {
        xml << "    <testcase classname=\"versor.check." << escape(sceneName) << "\" name=\"frame " << f.frame << " ("
            << escape(f.fileName) << ")\"";
        if (f.passed() || f.updated) {
            xml << "/>\n";
            continue;
        }
        const std::string message = f.goldenMissing ? "no golden " + f.goldenPath : describe(f.comparison, t);
        xml << ">\n      <failure message=\"" << escape(message) << "\">" << escape(message);
        if (const auto note = outcome.environmentNote()) xml << "\n" << escape(*note);
        xml << "</failure>\n    </testcase>\n";
    }
    xml << "  </testsuite>\n</testsuites>\n";
    return xml.str();
}

}  // namespace versor::regression

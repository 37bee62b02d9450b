// The HTML and JUnit reports of a check.
#include "versor/regression/report.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <filesystem>
#include <map>
#include <sstream>
#include <string_view>
#include <thread>

#include "versor/base/number_text.hpp"
#include "versor/image/image_file.hpp"
#include "versor/image/png_codec.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/text_escaping.hpp"

namespace versor::regression {

namespace {
// Text for JUnit XML, wherever it came from (a golden's metadata, a scene's
// name, a path): made visible as on the terminal, so a CI page shows the same
// \xNN the log does, then escaped for XML.
std::string junitText(std::string_view s) { return base::xmlEscaped(base::printable(s, std::string_view::npos)); }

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
    const auto bytes = base::readWholeFile(path, image::kMaxImageFileBytes);
    return bytes ? "data:image/png;base64," + base64(*bytes) : "";
}

/// The image at `path` at most kThumbnailSize pixels on its longer side, as
/// a PNG data: URI; "" when it cannot be read. Each thumbnail pixel is the
/// mean of the block of pixels it covers (colour weighted by alpha, so a
/// transparent pixel's colour does not bleed in).
std::string thumbnailUri(const std::string& path) {
    const auto file = image::readImageFile(path, image::FinalSymlink::Refuse, image::ImageContent::Pixels);
    if (!file || file->width <= 0 || file->height <= 0 || file->channels <= 0) return "";
    const int longer = std::max(file->width, file->height);
    const int step = (longer + kThumbnailSize - 1) / kThumbnailSize;  // the smallest whole factor that fits
    image::Image thumb;
    thumb.width = (file->width + step - 1) / step;
    thumb.height = (file->height + step - 1) / step;
    thumb.alpha = file->alphaChannel >= 0;
    thumb.channels = thumb.alpha ? 4 : 3;
    thumb.pixels.resize(thumb.byteCount());
    const int n = file->channels;
    const int colour[3] = {0, n >= 3 ? 1 : 0, n >= 3 ? 2 : 0};  // grey images give their one channel to all three
    for (int ty = 0; ty < thumb.height; ++ty)
        for (int tx = 0; tx < thumb.width; ++tx) {
            double sum[3] = {0, 0, 0}, alpha = 0;
            int count = 0;
            for (int y = ty * step; y < std::min(file->height, (ty + 1) * step); ++y)
                for (int x = tx * step; x < std::min(file->width, (tx + 1) * step); ++x) {
                    const float* p = file->pixels.data() + (std::size_t(y) * std::size_t(file->width) + std::size_t(x)) * std::size_t(n);
                    const double a = thumb.alpha ? p[file->alphaChannel] : 1.0;
                    for (int c = 0; c < 3; ++c) sum[c] += a * p[colour[c]];
                    alpha += a;
                    ++count;
                }
            // Bottom-up rows, as image::Image holds them.
            std::uint8_t* out = thumb.pixels.data() + std::size_t(thumb.height - 1 - ty) * thumb.rowBytes() + std::size_t(tx) * thumb.stride();
            const auto byte = [](double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
            for (int c = 0; c < 3; ++c) out[c] = byte(alpha > 0 ? sum[c] / alpha : 0);
            if (thumb.alpha) out[3] = byte(alpha / count);
        }
    const auto png = image::encodePng(path, thumb, {}, {});
    return png ? "data:image/png;base64," + base64(std::string(png->begin(), png->end())) : "";
}

/// The thumbnails of the frames `images` shows as thumbnails (the passing
/// ones of checked scenes), made on several threads: decoding the frames of a
/// large suite is most of a report's time. Decoders are safe to run side by
/// side (versor's PNG reader keeps no state; the image library serializes itself).
std::map<const FrameCheck*, std::string> thumbnailsOf(const std::vector<SceneCheck>& scenes, ReportImages images) {
    std::vector<const FrameCheck*> wanted;
    if (images == ReportImages::Failed)
        for (const SceneCheck& s : scenes)
            if (s.problem.empty() && !s.orphanFolder)
                for (const FrameCheck& f : s.outcome.frames)
                    if (f.passed() || f.updated) wanted.push_back(&f);
    std::vector<std::string> made(wanted.size());
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        for (std::size_t i = next++; i < wanted.size(); i = next++) made[i] = thumbnailUri(wanted[i]->actualPath);
    };
    const std::size_t helpers = std::min<std::size_t>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u) - 1, wanted.size());
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < helpers; ++k) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
    std::map<const FrameCheck*, std::string> byFrame;
    for (std::size_t i = 0; i < wanted.size(); ++i) byFrame.emplace(wanted[i], std::move(made[i]));
    return byFrame;
}

/// `path` as a link from the page in `directory`: relative, so the report
/// folder can be moved or downloaded whole, and percent-encoded.
std::string linkFrom(const std::string& directory, const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path from = fs::absolute(directory, ec).lexically_normal(), to = fs::absolute(path, ec).lexically_normal();
    const std::string relative = to.lexically_relative(from).generic_string();
    std::string out;
    for (const char c : relative) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) && u < 0x80) out += c;
        else if (std::string_view("/-._~").find(c) != std::string_view::npos) out += c;
        else {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", unsigned(u));
            out += hex;
        }
    }
    return out;
}

std::string statusOf(const FrameCheck& f) {
    if (f.goldenMissing) return f.updated ? "new golden" : "no golden";
    if (!f.recordProblem.empty() && !f.updated) return "fail";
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
figure img { display: block; max-width: 320px; border: 1px solid #ccc; image-rendering: pixelated; cursor: zoom-in; }
figure.sheet img { max-width: 100%; image-rendering: auto; }
.heat { display: flex; align-items: center; gap: 10px; font-size: 12px; color: #555; margin: 4px 0 0; flex-wrap: wrap; }
.heat .scale { display: block; position: relative; width: 240px; height: 12px; border: 1px solid #999; }
.heat .ticks { display: block; position: relative; width: 240px; height: 14px; }
.heat .ticks span { position: absolute; transform: translateX(-50%); font-family: ui-monospace, monospace; font-size: 10px; }
.heat .limit { position: absolute; top: -3px; bottom: -3px; width: 2px; background: #1d2026; }
.swatch { display: inline-block; width: 14px; height: 12px; border: 1px solid #999; vertical-align: middle; }
.swatch.ignored { background: repeating-linear-gradient(45deg, #40bfcc 0 3px, #555 3px 6px); }
.swatch.same { background: #7a7a7a; }
details.passing-images > summary { cursor: pointer; font-size: 12px; color: #555; }
#viewer { position: fixed; inset: 0; background: #16181c; z-index: 10; display: flex; flex-direction: column; }
#viewer[hidden] { display: none; }
#viewer .bar { display: flex; gap: 8px; align-items: center; padding: 8px 12px; color: #eee; font-size: 13px; flex-wrap: wrap; }
#viewer .bar button { background: #3a3f48; color: #eee; border: 1px solid #555; border-radius: 4px; padding: 2px 10px; cursor: pointer; }
#viewer .bar button.on { background: #6b7bd6; border-color: #6b7bd6; }
#viewer .bar .where { font-family: ui-monospace, monospace; min-width: 14ch; }
#viewer .bar .hint { color: #aaa; margin-left: auto; }
#viewer .pane { flex: 1; overflow: hidden; position: relative; cursor: grab; }
#viewer .pane.dragging { cursor: grabbing; }
#viewer .pane { display: flex; gap: 4px; }
#viewer .pane .cell { flex: 1; position: relative; overflow: hidden; }
#viewer .pane .cell .label { position: absolute; left: 8px; top: 6px; color: #eee; background: #16181ccc; padding: 1px 6px; border-radius: 3px; font-size: 12px; pointer-events: none; }
#viewer .pane:not(.side) .cell .label { display: none; }
#viewer .pane img { position: absolute; left: 0; top: 0; transform-origin: 0 0; image-rendering: pixelated; max-width: none; border: 0; }
figure.thumb img { max-width: 160px; }
.stack { position: relative; } .stack img.top { position: absolute; left: 0; top: 0; }
.controls { display: flex; gap: 8px; align-items: center; justify-content: center; margin-top: 4px; }
table.suite { border-collapse: collapse; background: #fff; margin: 0 0 12px; }
table.suite th, table.suite td { border: 1px solid #d5d8de; padding: 4px 10px; text-align: left; }
table.suite td.num { text-align: right; font-family: ui-monospace, monospace; }
table.suite tr.fail td:first-child { border-left: 4px solid #d93b3b; } table.suite tr.pass td:first-child { border-left: 4px solid #2e9e5b; }
.scene { margin: 28px 0 0; } .scene > h2 { font-size: 18px; margin: 0 0 6px; }
.accept { font-size: 13px; margin: 6px 0 12px; } .accept code { background: #eef0f3; padding: 2px 6px; border-radius: 3px; word-break: break-all; }
.accept button { margin-left: 6px; cursor: pointer; }
.folder-problem { background: #fde8e8; border-left: 4px solid #d93b3b; padding: 8px 12px; margin: 0 0 12px; }
.problem { background: #fde8e8; border-left: 4px solid #d93b3b; padding: 8px 12px; font-family: ui-monospace, monospace; white-space: pre-wrap; }
body.failures-only .passing, body.failures-only section.exact, body.failures-only section.pass,
body.failures-only section.updated { display: none; }
)css";

constexpr const char* kScript = R"js(
for (const button of document.querySelectorAll('button.copy')) {
  button.addEventListener('click', () => {
    const text = button.dataset.command, done = () => { button.textContent = 'copied'; setTimeout(() => { button.textContent = 'copy'; }, 1500); };
    if (navigator.clipboard && window.isSecureContext) navigator.clipboard.writeText(text).then(done);
    else {
      const area = document.createElement('textarea');
      area.value = text;
      document.body.appendChild(area);
      area.select();
      document.execCommand('copy');
      area.remove();
      done();
    }
  });
}
const only = document.getElementById('failures-only');
if (only) {
  const apply = () => document.body.classList.toggle('failures-only', only.checked);
  only.addEventListener('change', apply);
  apply();
}
for (const flip of document.querySelectorAll('.flip')) {
  // Each image is embedded once: the flip takes the sources of the frame's golden and actual.
  for (const img of flip.querySelectorAll('img[data-same]')) {
    const same = flip.closest('.images').querySelector(`figure:not(.flip) img[alt="${img.dataset.same}"]`);
    if (same) img.src = same.src;
  }
  const top = flip.querySelector('img.top'), slider = flip.querySelector('input'), label = flip.querySelector('.which');
  const show = v => { top.style.opacity = v / 100; label.textContent = v >= 50 ? 'actual' : 'golden'; };
  slider.addEventListener('input', () => show(slider.value));
  flip.querySelector('.flip-button').addEventListener('click', () => { slider.value = slider.value >= 50 ? 0 : 100; show(slider.value); });
  show(slider.value);
}
// The viewer: any image at full size, zoomed (wheel, + and -) around the
// cursor and panned by dragging; the golden, actual and difference of a
// frame switch in place (g, a, d) at the same zoom, so a change shows as a
// flicker, or stand side by side (s), each at the same zoom and place.
const viewer = document.getElementById('viewer');
if (viewer) {
  const pane = viewer.querySelector('.pane'), tabs = viewer.querySelector('.tabs'), sideButton = viewer.querySelector('.side');
  const zoomLabel = viewer.querySelector('.zoom'), where = viewer.querySelector('.where');
  let scale = 1, x = 0, y = 0, images = [], current = 0, side = false, cells = [], drag = null;
  // A thumbnail stands for its file beside the report, which the viewer shows.
  const full = im => im.dataset.full || im.src;
  const first = () => cells[0].querySelector('img');
  const place = () => {
    for (const cell of cells) cell.querySelector('img').style.transform = `translate(${x}px, ${y}px) scale(${scale})`;
    zoomLabel.textContent = Math.round(scale * 100) + '%';
  };
  const fit = () => {
    const r = cells[0].getBoundingClientRect(), big = first();
    scale = Math.min(r.width / big.naturalWidth, r.height / big.naturalHeight, 8);
    if (!(scale > 0)) scale = 1;
    x = (r.width - big.naturalWidth * scale) / 2;
    y = (r.height - big.naturalHeight * scale) / 2;
    place();
  };
  const zoomAt = (factor, cx, cy) => {
    const s = Math.min(64, Math.max(0.05, scale * factor));
    x = cx - (cx - x) * s / scale;
    y = cy - (cy - y) * s / scale;
    scale = s;
    place();
  };
  const centre = () => { const r = cells[0].getBoundingClientRect(); return [r.width / 2, r.height / 2]; };
  const actualSize = () => zoomAt(1 / scale, ...centre());
  // One cell for the image shown, or one each for golden, actual and difference side by side.
  const layout = () => {
    const shown = side ? images : [images[current]];
    cells = shown.map(im => {
      const cell = document.createElement('div'), img = document.createElement('img'), label = document.createElement('span');
      cell.className = 'cell';
      img.alt = im.alt;
      img.src = full(im);
      label.className = 'label';
      label.textContent = im.alt;
      cell.append(img, label);
      return cell;
    });
    pane.replaceChildren(...cells);
    pane.classList.toggle('side', side);
    sideButton.classList.toggle('on', side);
    [...tabs.children].forEach((b, k) => b.classList.toggle('on', side || k === current));
  };
  const show = i => {
    current = i;
    if (side) return;
    const big = first();
    big.src = full(images[i]);
    big.alt = cells[0].querySelector('.label').textContent = images[i].alt;
    [...tabs.children].forEach((b, k) => b.classList.toggle('on', k === i));
  };
  const fitWhenLoaded = () => {
    const big = first();
    if (big.complete && big.naturalWidth) fit();
    else big.onload = () => { big.onload = null; fit(); };
  };
  const setSide = on => {
    side = on && images.length > 1;
    layout();
    place();
    fitWhenLoaded();
  };
  const open = (img, sideBySide) => {
    const section = img.closest('section');
    images = section ? [...section.querySelectorAll('.images figure:not(.flip) img')] : [img];
    if (!images.length) images = [img];
    tabs.replaceChildren(...images.map((im, k) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = im.alt;
      b.addEventListener('click', () => { if (side) setSide(false); show(k); });
      return b;
    }));
    viewer.querySelector('.title').textContent = section ? section.querySelector('h2').firstChild.textContent : '';
    viewer.hidden = false;
    current = Math.max(0, images.findIndex(im => im.alt === img.alt));
    setSide(!!sideBySide);
  };
  const close = () => {
    viewer.hidden = true;
    // So that the same link opens the view again.
    if (location.hash.startsWith('#compare=')) try { history.replaceState(null, '', '#'); } catch (e) {}
  };
  for (const img of document.querySelectorAll('figure img')) img.addEventListener('click', e => { e.preventDefault(); open(img); });
  for (const button of document.querySelectorAll('button.side-by-side'))
    button.addEventListener('click', () => open(button.closest('.images').querySelector('figure:not(.flip) img'), true));
  viewer.querySelector('.close').addEventListener('click', close);
  viewer.querySelector('.fit').addEventListener('click', fit);
  viewer.querySelector('.one').addEventListener('click', actualSize);
  sideButton.addEventListener('click', () => setSide(!side));
  viewer.querySelector('.in').addEventListener('click', () => zoomAt(2, ...centre()));
  viewer.querySelector('.out').addEventListener('click', () => zoomAt(0.5, ...centre()));
  // Coordinates within the cell under the pointer: every cell shows the same place.
  const within = e => {
    const cell = e.target.closest && e.target.closest('.cell') || cells[0], r = cell.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  pane.addEventListener('wheel', e => {
    e.preventDefault();
    zoomAt(e.deltaY < 0 ? 1.25 : 0.8, ...within(e));
  }, { passive: false });
  pane.addEventListener('pointerdown', e => {
    drag = { px: e.clientX, py: e.clientY, x, y };
    pane.setPointerCapture(e.pointerId);
    pane.classList.add('dragging');
  });
  pane.addEventListener('pointermove', e => {
    const [cx, cy] = within(e), big = first();
    const px = Math.floor((cx - x) / scale), py = Math.floor((cy - y) / scale);
    where.textContent = px >= 0 && py >= 0 && px < big.naturalWidth && py < big.naturalHeight ? `pixel ${px}, ${py}` : '';
    if (!drag) return;
    x = drag.x + e.clientX - drag.px;
    y = drag.y + e.clientY - drag.py;
    place();
  });
  const endDrag = () => { drag = null; pane.classList.remove('dragging'); };
  pane.addEventListener('pointerup', endDrag);
  pane.addEventListener('pointercancel', endDrag);
  document.addEventListener('keydown', e => {
    if (viewer.hidden) return;
    const k = e.key.toLowerCase();
    if (k === 'escape') close();
    else if (k === '+' || k === '=') viewer.querySelector('.in').click();
    else if (k === '-') viewer.querySelector('.out').click();
    else if (k === '0') fit();
    else if (k === '1') actualSize();
    else if (k === 's') setSide(!side);
    else {
      const i = images.findIndex(im => im.alt[0] === k);
      if (i >= 0) { if (side) setSide(false); show(i); }
    }
  });
  // A link to #compare=FRAME (a frame's section) opens that frame side by side.
  const fromHash = () => {
    if (!location.hash.startsWith('#compare=')) return;
    const section = document.getElementById(decodeURIComponent(location.hash.slice(9)));
    const img = section && section.querySelector('.images figure:not(.flip) img');
    if (img) open(img, true);
  };
  window.addEventListener('hashchange', fromHash);
  fromHash();
}
)js";

constexpr const char* kViewer = R"html(<div id="viewer" hidden><div class="bar"><strong class="title"></strong><span class="tabs"></span>
<button type="button" class="side" title="golden, actual and difference side by side (s)">side by side</button><button type="button" class="fit">fit</button><button type="button" class="one">1:1</button><button type="button" class="in">+</button><button type="button" class="out">&minus;</button>
<span class="zoom"></span><span class="where"></span><span class="hint">wheel or +/&minus;: zoom &middot; drag: pan &middot; g, a, d: golden, actual, difference &middot; s: side by side &middot; 0: fit &middot; 1: 1:1 &middot; Esc: close</span>
<button type="button" class="close" title="close (Esc)">&times;</button></div><div class="pane"><div class="cell"><img alt=""><span class="label"></span></div></div></div>
)html";

// The colour scale of the difference images, drawn from differenceColour so
// the legend and the pictures cannot disagree, with the scene's `fail`
// threshold marked on it.
std::string heatLegend(const Tolerances& t) {
    const double top = std::log(kDifferenceScaleTop * 255);
    const auto at = [&](double levels) { return 100 * std::clamp(std::log(levels) / top, 0.0, 1.0); };
    std::string gradient = "linear-gradient(to right";
    for (int i = 0; i <= 16; ++i) {
        const double levels = std::exp(top * i / 16);
        const auto c = differenceColour(levels / 255);
        char stop[64];
        std::snprintf(stop, sizeof stop, ", rgb(%d,%d,%d) %.2f%%", int(std::lround(c[0] * 255)), int(std::lround(c[1] * 255)),
                      int(std::lround(c[2] * 255)), at(levels));
        gradient += stop;
    }
    gradient += ")";
    std::ostringstream out;
    out << "<div class=\"heat\"><span>difference of a pixel's channels, in 8-bit levels:</span><span><span class=\"scale\" "
           "style=\"background:"
        << gradient << "\">";
    if (t.fail * 255 >= 1)
        out << "<span class=\"limit\" style=\"left:" << base::significant(at(t.fail * 255), 4) << "%\" title=\"fail: "
            << base::significant(t.fail, 4) << "\"></span>";
    out << "</span><span class=\"ticks\">";
    for (const int levels : {1, 4, 16, 64})
        out << "<span style=\"left:" << base::significant(at(levels), 4) << "%\">" << levels << (levels == 64 ? "+" : "") << "</span>";
    out << "</span></span><span><span class=\"swatch same\"></span> the same (the golden in grey)</span>"
           "<span><span class=\"swatch ignored\"></span> not compared (ignore, masks)</span>"
           "<span>the bar on the scale: this scene's <code>fail</code>, "
        << base::significant(t.fail * 255, 3) << " levels</span></div>\n";
    return out.str();
}
}  // namespace

std::string frameMessage(const FrameCheck& f, const Tolerances& t) {
    if (f.goldenMissing) return "no golden " + f.goldenPath + (f.recordProblem.empty() ? "" : " (" + f.recordProblem + ")");
    if (!f.recordProblem.empty()) return "FAIL: " + f.recordProblem + " (its pixels: " + describe(f.comparison, t) + ")";
    return describe(f.comparison, t);
}

std::string failureSummary(const SceneCheck& s) {
    if (!s.problem.empty()) return "not checked: " + s.problem;
    if (s.orphanFolder) return s.outcome.obsoleteAllowed ? "" : "golden folder with no scene in the suite: " + s.file;
    std::string message;
    const auto add = [&](const std::string& m) { message += (message.empty() ? "" : "; ") + m; };
    if (s.failing()) {
        add(std::to_string(s.failing()) + " of " + std::to_string(s.outcome.frames.size()) + " frames fail");
        if (const FrameCheck* w = s.worstFailure()) add("worst, frame " + std::to_string(w->frame) + ": " + frameMessage(*w, s.tolerances));
    }
    for (const std::string& p : s.outcome.recordProblems) add(p);
    const auto obsolete = s.outcome.obsoleteFailing();
    if (!obsolete.empty())
        add(std::to_string(obsolete.size()) + (obsolete.size() == 1 ? " obsolete golden: " : " obsolete goldens, the first: ") + obsolete.front());
    return message;
}

std::size_t SceneCheck::failing() const {
    std::size_t n = 0;
    for (const FrameCheck& f : outcome.frames) n += (f.passed() || f.updated) ? 0 : 1;
    return n;
}

const FrameCheck* SceneCheck::worstFailure() const {
    const FrameCheck* worst = nullptr;
    for (const FrameCheck& f : outcome.frames) {
        if (f.passed() || f.updated) continue;
        // Frames that could not be compared (no golden, another size) come first: nothing about them is known.
        const auto rank = [](const FrameCheck& c) {
            return c.goldenMissing || c.comparison.verdict != Verdict::Fail ? 2.0 : c.comparison.maxError;
        };
        if (!worst || rank(f) > rank(*worst)) worst = &f;
    }
    return worst;
}

namespace {
// Whether any frame of the scene was measured: frames with no golden, an
// unreadable one or one of another size have no figures, and a scene of only
// such frames shows "–", not a 0 that reads as a perfect match.
bool measured(const SceneCheck& s) {
    return std::any_of(s.outcome.frames.begin(), s.outcome.frames.end(), [](const FrameCheck& f) {
        return !f.goldenMissing && (f.comparison.verdict == Verdict::Exact || f.comparison.verdict == Verdict::Pass ||
                                    f.comparison.verdict == Verdict::Fail);
    });
}
std::string figure(const SceneCheck& s, double value, int digits, const char* unit = "") {
    return measured(s) ? base::significant(value, digits) + unit : "–";
}

double worstMax(const SceneCheck& s) {
    double m = 0;
    for (const FrameCheck& f : s.outcome.frames) m = std::max(m, f.comparison.maxError);
    return m;
}
double worstMean(const SceneCheck& s) {
    double m = 0;
    for (const FrameCheck& f : s.outcome.frames) m = std::max(m, f.comparison.meanError);
    return m;
}
double worstPercent(const SceneCheck& s) {
    double m = 0;
    for (const FrameCheck& f : s.outcome.frames) m = std::max(m, f.comparison.differingPercent);
    return m;
}

// "30 pixels in 2 frames forgiven as anti-aliasing", or "" when none were.
std::string forgivenAntialiasing(const SceneCheck& s) {
    std::int64_t pixels = 0, frames = 0;
    for (const FrameCheck& f : s.outcome.frames) pixels += f.comparison.antialiased, frames += f.comparison.antialiased ? 1 : 0;
    if (pixels == 0) return "";
    return base::grouped(pixels) + (pixels == 1 ? " pixel in " : " pixels in ") + std::to_string(frames) +
           (frames == 1 ? " frame" : " frames") + " forgiven as anti-aliasing";
}

// The largest share of a frame's pixels the scene left out, "0%" when none.
std::string mostIgnored(const SceneCheck& s) {
    double most = 0;
    for (const FrameCheck& f : s.outcome.frames) {
        const double total = double(f.comparison.compared + f.comparison.ignored);
        if (total > 0) most = std::max(most, double(f.comparison.ignored) / total);
    }
    return base::significant(100 * most, 3) + "%";
}

/// The scenes in the order a reader wants them: those that could not be
/// checked, then failing ones, then passing ones; each group in suite order.
std::vector<const SceneCheck*> failuresFirst(const std::vector<SceneCheck>& scenes) {
    std::vector<const SceneCheck*> order;
    for (const SceneCheck& s : scenes) order.push_back(&s);
    std::stable_sort(order.begin(), order.end(), [](const SceneCheck* a, const SceneCheck* b) {
        const auto group = [](const SceneCheck* s) { return !s->problem.empty() ? 0 : s->failing() ? 1 : 2; };
        return group(a) < group(b);
    });
    return order;
}

// A command to paste, with a button that copies it.
std::string commandBlock(const std::string& label, const std::string& command) {
    return "<p class=\"accept\">" + base::htmlEscaped(label) + " <code>" + base::htmlEscaped(command) +
           "</code> <button type=\"button\" class=\"copy\" data-command=\"" + base::htmlEscaped(command) + "\">copy</button></p>\n";
}

void writeScene(std::ostringstream& html, const SceneCheck& scene, std::size_t index, bool alone, const std::string& directory,
                ReportImages images, const std::map<const FrameCheck*, std::string>& thumbnails) {
    const CheckOutcome& outcome = scene.outcome;
    const Tolerances& t = scene.tolerances;
    const std::string id = "scene-" + std::to_string(index);
    html << "<div class=\"scene" << (scene.passed() ? " passing" : "") << "\" id=\"" << id << "\"><h2>" << base::htmlEscaped(scene.name)
         << " <span class=\"figures\">" << base::htmlEscaped(scene.file) << "</span></h2>\n";
    if (!scene.problem.empty()) {
        html << "<p class=\"problem\">" << base::htmlEscaped(scene.problem) << "</p></div>\n";
        return;
    }
    if (scene.orphanFolder) {
        html << "<p class=\"" << (outcome.obsoleteAllowed ? "note" : "folder-problem") << "\">A golden folder with no scene in the suite"
             << (outcome.obsoleteAllowed ? " (allowed by --allow-obsolete)" : ": its scene was deleted or renamed, and its goldens check nothing")
             << ".</p>\n";
        if (!outcome.obsoleteAllowed) html << commandBlock("To accept its removal:", scene.acceptCommand);
        html << "</div>\n";
        return;
    }
    for (const std::string& p : outcome.recordProblems) html << "<p class=\"folder-problem\">" << base::htmlEscaped(p) << "</p>\n";
    if (!scene.passed() && !scene.acceptCommand.empty())
        html << commandBlock("To accept this scene's frames as drawn now:", scene.acceptCommand);
    // A failing scene opens with its checked frames at a glance, before the figures.
    if (!scene.passed() && !scene.sheetPath.empty())
        html << "<figure class=\"sheet\"><img alt=\"contact sheet of the checked frames\" src=\"" << dataUri(scene.sheetPath)
             << "\"><figcaption>this run's checked frames</figcaption></figure>\n";
    std::size_t exact = 0, pass = 0, fail = 0;
    const FrameCheck* firstFailure = nullptr;
    for (const FrameCheck& f : outcome.frames) {
        if (f.passed()) (f.comparison.verdict == Verdict::Exact ? exact : pass)++;
        else if (!f.updated) {
            ++fail;
            if (!firstFailure) firstFailure = &f;
        }
    }
    html << "<p class=\"summary\">" << outcome.frames.size() << " frames compared: " << exact << " exact, " << pass
         << " within tolerance, " << fail << " failing. Tolerances:";
    for (const scene::CheckMetric m : scene::kAllCheckMetrics)  // named as their flags, "fail-percent 0.05%"
        if (m != scene::CheckMetric::SsimFail || t.metric == scene::CompareMetric::Ssim)
            html << (m == scene::kAllCheckMetrics.front() ? " " : ", ") << scene::infoOf(m).flag.substr(2) << " "
                 << base::significant(scene::fieldOf(t, m), 4) << (m == scene::CheckMetric::FailPercent ? "%" : "");
    if (t.metric == scene::CompareMetric::Ssim) html << ", metric ssim";
    if (t.antialiasing == scene::AntialiasingMode::Tolerate) html << ", antialiasing tolerate";
    if (const std::string forgiven = forgivenAntialiasing(scene); !forgiven.empty()) html << "; " << forgiven;
    html << ". This run: " << base::htmlEscaped(outcome.environment.describe()) << ".</p>\n";
    if (const auto note = outcome.environmentNote()) html << "<p class=\"note\">" << base::htmlEscaped(*note) << "</p>\n";
    if (!outcome.obsolete.empty()) {
        const bool fails = !outcome.obsoleteFailing().empty();
        html << "<p class=\"" << (fails ? "folder-problem" : "note") << "\">Obsolete goldens (no frame the scene compares uses them; "
             << (fails ? "they fail the check; <code>--update obsolete</code> removes them" : "allowed by --allow-obsolete") << "):";
        for (const std::string& o : outcome.obsolete) html << " <code>" << base::htmlEscaped(o) << "</code>";
        html << "</p>\n";
    }
    // The error strip spans the whole sequence: each checked frame is a bar at
    // its place in time, as tall as its largest error is near the hard limit.
    html << "<div class=\"strip\" title=\"largest error per frame, over the whole sequence\">";
    const double length = double(std::max<std::int64_t>(outcome.sequenceLength, 1));
    // A report of one scene keeps the anchors it always had: #frame-N.
    const auto anchor = [&](const FrameCheck& f) { return (alone ? "" : id + "-") + "frame-" + std::to_string(f.frame); };
    for (const FrameCheck& f : outcome.frames) {
        const double failed = f.passed() || f.updated ? 0 : 1;
        const double h = std::max(failed * 60, std::min(100.0, 6 + 94 * f.comparison.maxError / t.hardFail));
        html << "<a href=\"#" << anchor(f) << "\" class=\"" << cssClass(f) << (&f == firstFailure ? " first" : "")
             << "\" style=\"left:" << base::significant(100 * double(f.frame) / length, 4) << "%;width:"
             << base::significant(100 / length, 4) << "%;height:" << std::to_string(int(std::lround(h)))
             << "%\" title=\"frame " << f.frame << ": " << statusOf(f)
             << ", max error " << base::significant(f.comparison.maxError, 4) << "\"></a>";
    }
    html << "</div>\n<p class=\"legend\">The strip is the whole sequence, frame 0 at the left and frame "
         << outcome.sequenceLength - 1 << " at the right; each checked frame is a bar, as tall as its largest error "
            "(full height at the hard limit). Green: exact or within tolerance; red: failing";
    if (firstFailure) html << "; the first failing frame, <a href=\"#" << anchor(*firstFailure) << "\">frame " << firstFailure->frame << "</a>, is outlined";
    html << ".</p>\n";
    if (std::any_of(outcome.frames.begin(), outcome.frames.end(), [](const FrameCheck& f) { return !f.diffPath.empty(); }))
        html << heatLegend(t);

    for (const FrameCheck& f : outcome.frames) {
        html << "<section id=\"" << anchor(f) << "\" class=\"" << cssClass(f) << "\"><h2>frame "
             << f.frame << " (" << base::htmlEscaped(f.fileName) << ")<span class=\"badge " << cssClass(f) << "\">" << statusOf(f)
             << "</span></h2>\n";
        html << "<p class=\"figures\">" << base::htmlEscaped(f.goldenMissing ? "no golden to compare with" : frameMessage(f, t))
             << "</p>\n<div class=\"images\">";
        // A passing frame keeps its images a click away: the page is about what failed.
        const bool fold = f.passed() || f.updated;
        // A golden that is no image is not embedded: the page shows images only.
        const bool showGolden = !f.goldenMissing && f.comparison.verdict != Verdict::Unreadable;
        if (fold && images == ReportImages::Failed) {
            // A thumbnail of the frame and links to its files beside the
            // report: a suite of large frames would otherwise make a page of
            // hundreds of megabytes. The viewer opens the files themselves.
            const std::string actualLink = linkFrom(directory, f.actualPath);
            html << "<figure class=\"thumb\"><a href=\"" << base::htmlEscaped(actualLink) << "\"><img alt=\"actual\" data-full=\""
                 << base::htmlEscaped(actualLink) << "\" src=\"" << (thumbnails.count(&f) ? thumbnails.at(&f) : "")
                 << "\"></a><figcaption>actual, a thumbnail: <a href=\"" << base::htmlEscaped(actualLink) << "\">full size</a>";
            if (!f.diffPath.empty()) {
                const std::string diffLink = linkFrom(directory, f.diffPath);
                html << ", <a href=\"" << base::htmlEscaped(diffLink) << "\">difference</a>";
            }
            html << "</figcaption></figure></div></section>\n";
            continue;
        }
        if (fold) html << "<details class=\"passing-images\"><summary>images</summary><div class=\"images\">";
        const std::string golden = showGolden ? dataUri(f.goldenPath) : "", actual = dataUri(f.actualPath);
        if (!golden.empty()) html << "<figure><img alt=\"golden\" src=\"" << golden << "\"><figcaption>golden</figcaption></figure>";
        html << "<figure><img alt=\"actual\" src=\"" << actual << "\"><figcaption>actual</figcaption></figure>";
        if (!f.diffPath.empty())
            html << "<figure><img alt=\"difference\" src=\"" << dataUri(f.diffPath)
                 << "\"><figcaption>difference (the scale below)</figcaption></figure>";
        // The flip's images are the golden's and the actual's above, given
        // their source by the script: each image is embedded once.
        if (!golden.empty())
            html << "<figure class=\"flip\"><div class=\"stack\"><img alt=\"golden\" data-same=\"golden\"><img class=\"top\" alt=\"actual\" "
                    "data-same=\"actual\"></div><div class=\"controls\">golden<input type=\"range\" min=\"0\" max=\"100\" value=\"100\">actual"
                    "<button type=\"button\" class=\"flip-button\">flip</button><button type=\"button\" class=\"side-by-side\" title=\"golden, actual "
                    "and difference side by side, at the same zoom and place (s)\">side by side</button></div><figcaption>showing <span "
                    "class=\"which\">actual</span></figcaption></figure>";
        if (fold) html << "</div></details>";
        html << "</div>";
        html << "</section>\n";
    }
    html << "</div>\n";
}

std::vector<SceneCheck> suiteOfOne(const std::string& sceneName, const CheckOutcome& outcome, const Tolerances& t) {
    SceneCheck s;
    s.name = sceneName;
    s.outcome = outcome;
    s.tolerances = t;
    return {std::move(s)};
}
}  // namespace

std::optional<ReportImages> parseReportImages(std::string_view name) {
    if (name == "failed") return ReportImages::Failed;
    if (name == "all") return ReportImages::All;
    return std::nullopt;
}

std::optional<std::string> writeReports(const std::string& directory, const std::vector<SceneCheck>& scenes,
                                        const std::string& acceptAll, ReportImages images) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(directory, ec);
    if (ec) return "cannot create the report folder " + base::printable(directory, 4096) + ": " + ec.message();

    const std::string title = scenes.size() == 1 ? "versor check: " + scenes.front().name : "versor check: a suite of " + std::to_string(scenes.size()) + " scenes";
    std::size_t frames = 0, failing = 0, failingScenes = 0;
    for (const SceneCheck& s : scenes) {
        frames += s.outcome.frames.size();
        failing += s.failing();
        failingScenes += s.passed() ? 0 : 1;
    }
    std::ostringstream html;
    html << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << base::htmlEscaped(title) << "</title><style>"
         << kStyle << "</style></head><body>\n<h1>" << base::htmlEscaped(title) << "</h1>\n<p class=\"summary\">" << scenes.size()
         << (scenes.size() == 1 ? " scene, " : " scenes, ") << failingScenes << " failing; " << frames << " frames checked, "
         << failing << " failing.</p>\n";
    if (!acceptAll.empty()) html << commandBlock("To accept every failing scene as drawn now:", acceptAll);
    html << "<table class=\"suite\"><tr><th>scene</th><th>frames checked</th><th>failing</th><th>worst max error</th>"
            "<th>worst mean error</th><th>worst % differing</th></tr>\n";
    const std::vector<const SceneCheck*> order = failuresFirst(scenes);
    const auto indexOf = [&](const SceneCheck* s) { return std::size_t(s - scenes.data()); };
    for (const SceneCheck* s : order) {
        html << "<tr class=\"" << (s->passed() ? "pass passing" : "fail") << "\"><td><a href=\"#scene-" << indexOf(s) << "\">"
             << base::htmlEscaped(s->name) << "</a></td>";
        if (!s->problem.empty() || s->orphanFolder) {
            html << "<td colspan=\"5\">" << base::htmlEscaped(s->orphanFolder ? (s->passed() ? "golden folder with no scene (allowed)" : failureSummary(*s))
                                                                 : "not checked: " + s->problem)
                 << "</td></tr>\n";
            continue;
        }
        html << "<td class=\"num\">" << s->outcome.frames.size() << "</td><td class=\"num\">" << s->failing()
             << "</td><td class=\"num\">" << figure(*s, worstMax(*s), 4) << "</td><td class=\"num\">"
             << figure(*s, worstMean(*s), 3) << "</td><td class=\"num\">" << figure(*s, worstPercent(*s), 3, "%")
             << "</td></tr>\n";
    }
    html << "</table>\n<p><label><input type=\"checkbox\" id=\"failures-only\""
         << (failingScenes ? " checked" : "") << "> failures only</label></p>\n";
    const auto thumbnails = thumbnailsOf(scenes, images);
    for (const SceneCheck* s : order) writeScene(html, *s, indexOf(s), scenes.size() == 1, directory, images, thumbnails);
    html << kViewer << "<script>" << kScript << "</script>\n</body></html>\n";

    const fs::path dir(directory);
    if (auto problem = base::failureMessage(base::replaceFile(dir / "index.html", html.str()))) return problem;
    return base::failureMessage(base::replaceFile(dir / "junit.xml", junitXml(scenes)));
}

std::optional<std::string> writeReports(const std::string& directory, const std::string& sceneName,
                                        const CheckOutcome& outcome, const Tolerances& t) {
    return writeReports(directory, suiteOfOne(sceneName, outcome, t));
}

namespace {
// What fails a scene's golden folder as a whole (its manifest's problems, obsolete
// goldens, a folder with no scene), one item a line; empty when nothing does.
std::vector<std::string> folderProblems(const SceneCheck& s) {
    std::vector<std::string> problems = s.outcome.recordProblems;
    for (const std::string& o : s.outcome.obsoleteFailing())
        problems.push_back(s.orphanFolder ? "golden folder with no scene in the suite (its scene was deleted or renamed): " + o
                                          : "obsolete golden (no frame the scene compares uses it): " + o);
    return problems;
}
// A scene has a "golden folder" test case when its folder was judged: always
// for an orphan folder, and whenever anything about the folder fails.
bool hasFolderCase(const SceneCheck& s) { return s.orphanFolder || !folderProblems(s).empty(); }
}  // namespace

namespace {
// JUnit's time: decimal seconds (xs:decimal, so never "1e-05"), to the millisecond.
std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", std::isfinite(s) ? std::max(0.0, s) : 0.0);
    return text;
}
}  // namespace

std::string junitXml(const std::vector<SceneCheck>& scenes) {
    std::size_t tests = 0, failures = 0, errors = 0;
    for (const SceneCheck& s : scenes) {
        const bool folderFails = !folderProblems(s).empty();
        tests += s.problem.empty() ? s.outcome.frames.size() + (hasFolderCase(s) ? 1 : 0) : 0;
        failures += s.failing() + (folderFails ? 1 : 0);
        errors += s.problem.empty() ? 0 : 1;
    }
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"versor check\" tests=\"" << tests
        << "\" failures=\"" << failures << "\" errors=\"" << errors << "\">\n";
    for (const SceneCheck& s : scenes) {
        const std::string name = junitText(s.name);
        if (!s.problem.empty()) {
            // A scene that could not be checked is one testcase in error.
            xml << "  <testsuite name=\"" << name << "\" tests=\"1\" failures=\"0\" errors=\"1\">\n    <testcase classname=\"versor.check."
                << name << "\" name=\"load\" file=\"" << junitText(s.file) << "\" line=\"" << s.line << "\">\n      <error message=\"" << junitText(s.problem) << "\">" << junitText(s.problem)
                << "</error>\n    </testcase>\n  </testsuite>\n";
            continue;
        }
        const std::vector<std::string> problems = folderProblems(s);
        xml << "  <testsuite name=\"" << name << "\" tests=\"" << s.outcome.frames.size() + (hasFolderCase(s) ? 1 : 0)
            << "\" failures=\"" << s.failing() + (problems.empty() ? 0 : 1) << "\">\n";
        const auto note = s.outcome.environmentNote();
        for (const FrameCheck& f : s.outcome.frames) {
            // The scene file and the frame, so a CI page links each case to
            // its source and can group by frame; the time the frame took.
            xml << "    <testcase classname=\"versor.check." << name << "\" name=\"frame " << f.frame << " ("
                << junitText(f.fileName) << ")\" file=\"" << junitText(s.file) << "\" line=\"" << s.line << "\" time=\""
                << seconds(f.seconds) << "\">\n      <properties><property name=\"frame\" value=\"" << f.frame
                << "\"/></properties>\n";
            if (f.passed() || f.updated) {
                // A pass that left pixels out says how many, as the terminal does.
                if (f.comparison.ignored != 0 || f.comparison.antialiased != 0)
                    xml << "      <system-out>" << junitText(frameMessage(f, s.tolerances)) << "</system-out>\n";
                xml << "    </testcase>\n";
                continue;
            }
            const std::string message = frameMessage(f, s.tolerances);
            xml << "      <failure message=\"" << junitText(message) << "\">" << junitText(message);
            if (note) xml << "\n" << junitText(*note);
            if (!s.acceptCommand.empty()) xml << "\nto accept: " << junitText(s.acceptCommand);
            xml << "</failure>\n    </testcase>\n";
        }
        if (hasFolderCase(s)) {
            xml << "    <testcase classname=\"versor.check." << name << "\" name=\"golden folder\" file=\"" << junitText(s.file) << "\"";
            if (problems.empty()) xml << "/>\n";
            else {
                std::string all;
                for (const std::string& p : problems) all += (all.empty() ? "" : "\n") + p;
                xml << ">\n      <failure message=\"" << junitText(problems.front()) << "\">" << junitText(all);
                if (!s.acceptCommand.empty()) xml << "\nto accept: " << junitText(s.acceptCommand);
                xml << "</failure>\n    </testcase>\n";
            }
        }
        xml << "  </testsuite>\n";
    }
    xml << "</testsuites>\n";
    return xml.str();
}

std::string junitXml(const std::string& sceneName, const CheckOutcome& outcome, const Tolerances& t) {
    return junitXml(suiteOfOne(sceneName, outcome, t));
}

std::string markdownSummary(const std::vector<SceneCheck>& scenes, const std::string& acceptAll) {
    // Table cells hold text from files (names, messages): printable, and no '|' or markup.
    const auto cell = [](std::string_view s) {
        std::string out;
        for (const char c : base::printable(s, 400)) {
            if (c == '|') out += "\\|";
            else if (c == '<') out += "&lt;";
            else if (c == '>') out += "&gt;";
            else if (c == '`' || c == '*' || c == '_' || c == '[' || c == ']') (out += '\\') += c;
            else out += c;
        }
        return out;
    };
    // A command as a code span, verbatim; one holding a backtick (from a
    // path) could end the span early, so it is given as escaped text instead.
    const auto code = [&](const std::string& command) {
        const std::string text = base::printable(command, 16384);
        return text.find('`') == std::string::npos ? "`" + text + "`" : cell(text);
    };
    std::size_t frames = 0, failing = 0, failingScenes = 0;
    for (const SceneCheck& s : scenes) {
        frames += s.outcome.frames.size();
        failing += s.failing();
        failingScenes += s.passed() ? 0 : 1;
    }
    std::ostringstream md;
    md << "## versor check: " << (failingScenes ? "FAIL" : "pass") << "\n\n" << scenes.size()
       << (scenes.size() == 1 ? " scene, " : " scenes, ") << failingScenes << " failing; " << frames << " frames checked, "
       << failing << " failing.\n\n| scene | frames checked | failing | worst max error | worst mean error | most ignored | why it fails |\n"
       << "|---|---:|---:|---:|---:|---:|---|\n";
    for (const SceneCheck* s : failuresFirst(scenes)) {
        md << "| " << (s->passed() ? "" : "❌ ") << cell(s->name) << " | ";
        if (!s->problem.empty() || s->orphanFolder) {
            md << "– | – | – | – | – | " << cell(s->orphanFolder ? (s->passed() ? "golden folder with no scene (allowed)" : failureSummary(*s))
                                                           : "not checked: " + s->problem)
               << " |\n";
            continue;
        }
        md << s->outcome.frames.size() << " | " << s->failing() << " | " << figure(*s, worstMax(*s), 4) << " | "
           << figure(*s, worstMean(*s), 3) << " | " << mostIgnored(*s) << " | ";
        if (!s->passed()) md << cell(failureSummary(*s));
        md << " |\n";
    }
    md << "\n";
    bool forgave = false;
    for (const SceneCheck& s : scenes)
        if (const std::string forgiven = forgivenAntialiasing(s); !forgiven.empty())
            md << "- " << cell(s.name) << ": " << cell(forgiven) << "\n", forgave = true;
    if (forgave) md << "\n";
    // The commands to accept what failed, to paste (code spans keep them verbatim).
    bool any = false;
    for (const SceneCheck* s : failuresFirst(scenes)) {
        if (s->passed() || s->acceptCommand.empty()) continue;
        if (!any) md << "To accept a scene's frames as drawn now:\n\n";
        any = true;
        md << "- " << cell(s->name) << ": " << code(s->acceptCommand) << "\n";
    }
    if (any) md << "\n";
    if (!acceptAll.empty()) md << "To accept every failing scene: " << code(acceptAll) << "\n\n";
    return md.str();
}

}  // namespace versor::regression

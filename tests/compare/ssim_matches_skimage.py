"""`versor diff A B --metric ssim` prints the mean SSIM scikit-image computes (Debian's
python3-skimage, structural_similarity with gaussian_weights=True, sigma=1.5,
use_sample_covariance=False, data_range=1.0 on luma), to 1e-6, and names its worst window, on
drawn pairs and on rendered frames a key angle apart.

    ssim_matches_skimage.py VERSOR PAIRS_TOOL SCENES_DIR WORK_DIR

Luma is computed here from the PNG bytes (tests/python/png_reading.py, not versor's decoder):
skimage's rgb2gray weights on the colour over black (straight colour times alpha), as
regression/ssim.hpp documents."""
import pathlib
import re
import subprocess
import sys

import numpy as np
from skimage.metrics import structural_similarity

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "python"))
from png_reading import read_png  # noqa: E402

RGB2GRAY = np.array([0.2125, 0.7154, 0.0721])  # skimage.color.rgb2gray's weights


def luma(path):
    pixels = read_png(path).astype(np.float64) / 255
    colour = pixels[..., :3] * (pixels[..., 3:4] if pixels.shape[2] == 4 else 1.0)
    return colour @ RGB2GRAY


def main():
    versor, pairs_tool, scenes, work = sys.argv[1:5]
    work = pathlib.Path(work)
    pairs = work / "pairs"
    pairs.mkdir(parents=True, exist_ok=True)
    for old in pairs.glob("*.png"):
        old.unlink()
    subprocess.run([pairs_tool, "pairs", str(pairs)], check=True)
    here = pathlib.Path(__file__).resolve().parent
    subprocess.run([str(here / "rendered-pairs"), versor, scenes, str(pairs)], check=True)
    failures, checked = [], 0
    for a in sorted(pairs.glob("*-a.png")):
        b = a.with_name(a.name[:-len("-a.png")] + "-b.png")
        x, y = luma(a), luma(b)
        expected, full = structural_similarity(x, y, gaussian_weights=True, sigma=1.5, use_sample_covariance=False,
                                               data_range=1.0, channel_axis=None, full=True)
        run = subprocess.run([versor, "diff", str(a), str(b), "--metric", "ssim"], capture_output=True, text=True)
        lines = run.stdout.splitlines()
        found = [float(line.split()[1]) for line in lines if re.fullmatch(r"ssim \S+", line)]
        worst = re.search(r"worst (\S+) at \((\d+), (\d+)\)", run.stdout)
        checked += 1
        name = a.name[:-len("-a.png")]
        if len(found) != 1 or not worst:
            failures.append(f"{name}: no 'ssim MEAN' line or worst window in: {run.stdout!r} {run.stderr!r}")
            continue
        pad = 5  # (win_size - 1) // 2 for win_size 11: skimage averages inside this border
        inner = full[pad:-pad, pad:-pad]
        wx, wy = int(worst.group(2)), int(worst.group(3))
        print(f"{name}: versor {found[0]:.10f}, skimage {expected:.10f}, worst {worst.group(1)} at ({wx}, {wy}), "
              f"skimage's least {inner.min():.6f}")
        if abs(found[0] - expected) > 1e-6:
            failures.append(f"{name}: versor's mean SSIM {found[0]!r} is not skimage's {expected!r}")
        # The worst window: inside the border, and as low as skimage's lowest.
        if not (pad <= wx < x.shape[1] - pad and pad <= wy < x.shape[0] - pad) or abs(full[wy, wx] - inner.min()) > 1e-6:
            failures.append(f"{name}: versor's worst window ({wx}, {wy}) has skimage's SSIM {full[wy, wx]!r}, "
                            f"not the least, {inner.min()!r}")
    if checked < 10:
        failures.append(f"only {checked} image pairs compared, fewer than 10")
    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

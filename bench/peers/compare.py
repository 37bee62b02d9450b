#!/usr/bin/python3
"""Times versor against VTK on the same workloads, alternating runs.

For each workload: `versor export` gives VTK the same mesh and `versor sample` the same poses;
then ROUNDS rounds each run `versor render` and bench/peers/vtk_render.py once, in turn, as
whole processes, into fresh folders. It prints, per workload and renderer, the median wall
time, the spread (max - min) and the median peak resident set (wait4's ru_maxrss), then the
versor/VTK ratios. Alternating keeps slow phases of a shared machine from landing on one side.

Beside them it prints versor's wall time over its floor: the drawing thread's own time (evaluate,
draw and read back, from `versor render --timings`, over the GL contexts drawing at once), the
least a render of those frames could take with encoding and start-up hidden. Where VTK cannot be
imported it says so and prints versor against its floor alone.

VTK 9.1 needs an X server: run this under xvfb-run (the Makefile's bench-peers does). The X
server's own time and memory are not counted, which favours VTK.

Usage: compare.py VERSOR ROUNDS WORKLOAD.toml...
"""
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def run(command, **kwargs):
    """Wall seconds, peak resident MiB and standard output of one whole process."""
    with tempfile.TemporaryFile() as errors, tempfile.TemporaryFile() as output:
        start = time.perf_counter()
        process = subprocess.Popen(command, stdout=output, stderr=errors, **kwargs)
        _, status, usage = os.wait4(process.pid, 0)
        seconds = time.perf_counter() - start
        code = os.waitstatus_to_exitcode(status)
        if code != 0:
            errors.seek(0)
            sys.stderr.write(errors.read().decode(errors="replace"))
            sys.exit("failed (exit %d): %s" % (code, " ".join(command)))
        output.seek(0)
        text = output.read().decode(errors="replace")
    return seconds, usage.ru_maxrss / 1024.0, text


def drawing_floor(timings, frames):
    """Seconds the drawing thread worked (evaluate + draw + read back, milliseconds a frame in
    --timings, summed over the contexts), over the contexts drawing at once."""
    stages = re.search(r"evaluate ([0-9.]+)\s+draw ([0-9.]+)\s+read back ([0-9.]+)", timings)
    contexts = re.search(r"GL contexts (\d+)", timings)
    if not stages or not contexts:
        sys.exit("versor render --timings printed no stage timings:\n" + timings)
    per_frame = sum(float(stages.group(i)) for i in (1, 2, 3)) / 1e3
    return per_frame * frames / max(1, int(contexts.group(1)))


def vtk_missing():
    """Why VTK cannot run here, or None when it can."""
    probe = subprocess.run(["/usr/bin/python3", "-c", "import vtk"], stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE)
    if probe.returncode != 0:
        lines = probe.stderr.decode(errors="replace").strip().splitlines()
        return "python3 cannot import vtk (%s)" % (lines[-1] if lines else "exit %d" % probe.returncode)
    return None


def frames_in(folder):
    return sum(1 for name in os.listdir(folder) if name.endswith(".png"))


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    versor, rounds, workloads = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
    missing = vtk_missing()
    peers = ("versor",) if missing else ("versor", "VTK")
    scratch = tempfile.mkdtemp(prefix="versor-peers-")
    rows = []
    try:
        for workload in workloads:
            name = os.path.splitext(os.path.basename(workload))[0]
            mesh = os.path.join(scratch, name + ".glb")
            poses = os.path.join(scratch, name + ".jsonl")
            subprocess.run([versor, "export", workload, "-o", mesh], check=True, stdout=subprocess.DEVNULL)
            with open(poses, "w") as out:
                subprocess.run([versor, "sample", workload], check=True, stdout=out)
            times = {"versor": [], "VTK": []}
            memory = {"versor": [], "VTK": []}
            floors = []
            counts = {}
            for r in range(rounds):
                for who in peers:
                    folder = os.path.join(scratch, "%s-%s-%d" % (name, who, r))
                    if who == "versor":
                        command = [versor, "render", workload, "-o", folder, "-q", "--timings"]
                    else:
                        command = ["/usr/bin/python3", os.path.join(HERE, "vtk_render.py"), workload, mesh, poses, folder]
                    seconds, mib, text = run(command)
                    times[who].append(seconds)
                    memory[who].append(mib)
                    counts[who] = frames_in(folder)
                    if who == "versor":
                        floors.append(drawing_floor(text, counts[who]))
                    shutil.rmtree(folder)
            if not missing and counts["versor"] != counts["VTK"]:
                sys.exit("%s: versor wrote %d frames, VTK %d" % (name, counts["versor"], counts["VTK"]))
            rows.append((name, counts["versor"], times, memory, floors))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    # versor/floor: 1.0 would be a render as fast as its drawing thread alone.
    if missing:
        print("VTK is absent: %s; versor against its floor only (make bench-peers installs VTK from "
              "bench/peers/deps.txt)" % missing)
        print("%d rounds a workload; whole processes; medians" % rounds)
        print("| workload | frames | versor s | spread | floor s | versor/floor | versor MiB |")
        print("|---|---|---|---|---|---|---|")
        for name, frames, times, memory, floors in rows:
            tv, fv = statistics.median(times["versor"]), statistics.median(floors)
            print("| %s | %d | %.3f | %.3f | %.3f | %.2fx | %.1f |" % (
                name, frames, tv, max(times["versor"]) - min(times["versor"]), fv, tv / fv,
                statistics.median(memory["versor"])))
        return
    print("%d alternating rounds a workload; whole processes; medians" % rounds)
    print("| workload | frames | versor s | spread | VTK s | spread | versor MiB | VTK MiB | VTK/versor time | versor/VTK memory "
          "| floor s | versor/floor |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, frames, times, memory, floors in rows:
        tv, tk = statistics.median(times["versor"]), statistics.median(times["VTK"])
        mv, mk = statistics.median(memory["versor"]), statistics.median(memory["VTK"])
        fv = statistics.median(floors)
        print("| %s | %d | %.3f | %.3f | %.3f | %.3f | %.1f | %.1f | %.2fx | %.2f | %.3f | %.2fx |" % (
            name, frames, tv, max(times["versor"]) - min(times["versor"]), tk,
            max(times["VTK"]) - min(times["VTK"]), mv, mk, tk / tv, mv / mk, fv, tv / fv))


if __name__ == "__main__":
    main()

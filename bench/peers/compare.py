#!/usr/bin/python3
"""Times versor against VTK on the same workloads, alternating runs.

For each workload: `versor export` gives VTK the same mesh and `versor sample` the same poses;
then ROUNDS rounds each run `versor render` and bench/peers/vtk_render.py once, in turn, as
whole processes, into fresh folders. It prints, per workload and renderer, the median wall
time, the spread (max - min) and the median peak resident set (wait4's ru_maxrss), then the
versor/VTK ratios. Alternating keeps slow phases of a shared machine from landing on one side.

VTK 9.1 needs an X server: run this under xvfb-run (the Makefile's bench-peers does). The X
server's own time and memory are not counted, which favours VTK.

Usage: compare.py VERSOR ROUNDS WORKLOAD.toml...
"""
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def run(command, **kwargs):
    """Wall seconds and peak resident MiB of one whole process."""
    with tempfile.TemporaryFile() as errors:
        start = time.perf_counter()
        process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=errors, **kwargs)
        _, status, usage = os.wait4(process.pid, 0)
        seconds = time.perf_counter() - start
        code = os.waitstatus_to_exitcode(status)
        if code != 0:
            errors.seek(0)
            sys.stderr.write(errors.read().decode(errors="replace"))
            sys.exit("failed (exit %d): %s" % (code, " ".join(command)))
    return seconds, usage.ru_maxrss / 1024.0


def frames_in(folder):
    return sum(1 for name in os.listdir(folder) if name.endswith(".png"))


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    versor, rounds, workloads = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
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
            counts = {}
            for r in range(rounds):
                for who in ("versor", "VTK"):
                    folder = os.path.join(scratch, "%s-%s-%d" % (name, who, r))
                    if who == "versor":
                        command = [versor, "render", workload, "-o", folder]
                    else:
                        command = ["/usr/bin/python3", os.path.join(HERE, "vtk_render.py"), workload, mesh, poses, folder]
                    seconds, mib = run(command)
                    times[who].append(seconds)
                    memory[who].append(mib)
                    counts[who] = frames_in(folder)
                    shutil.rmtree(folder)
            if counts["versor"] != counts["VTK"]:
                sys.exit("%s: versor wrote %d frames, VTK %d" % (name, counts["versor"], counts["VTK"]))
            rows.append((name, counts["versor"], times, memory))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    print("%d alternating rounds a workload; whole processes; medians" % rounds)
    print("| workload | frames | versor s | spread | VTK s | spread | versor MiB | VTK MiB | VTK/versor time | versor/VTK memory |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, frames, times, memory in rows:
        tv, tk = statistics.median(times["versor"]), statistics.median(times["VTK"])
        mv, mk = statistics.median(memory["versor"]), statistics.median(memory["VTK"])
        print("| %s | %d | %.3f | %.3f | %.3f | %.3f | %.1f | %.1f | %.2fx | %.2f |" % (
            name, frames, tv, max(times["versor"]) - min(times["versor"]), tk,
            max(times["VTK"]) - min(times["VTK"]), mv, mk, tk / tv, mv / mk))


if __name__ == "__main__":
    main()

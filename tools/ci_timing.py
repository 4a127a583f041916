#!/usr/bin/python3
"""Where the CI run's time goes (docs/performance.md "CI wall time").

  tools/ci_timing.py run --work DIR [--repo PATH] [--rev REV]
      a fresh clone of REV (default main) of PATH (default this checkout) in DIR/src, then its
      `.ci/run` unchanged, as CI runs it: empty compiler cache (CCACHE_DIR=DIR/ccache) and modal
      cache (WTSIM_CACHE_DIR=DIR/modal_cache, a fresh machine's ~/.cache/wtsim), with
      cmake/compile_timer.sh as compiler and linker launcher (CMAKE_CXX_{COMPILER,LINKER}_LAUNCHER
      from the environment) writing DIR/compile_times.txt; the whole run under /usr/bin/time
      (DIR/ci_time.txt), its output in DIR/ci.log.
  tools/ci_timing.py ctest --work DIR [--label-exclude sanitize]
      ctest -j2 once more in that clone's Release tree on its own (same environment, under
      /usr/bin/time: DIR/ctest_time.txt, output DIR/ctest.log): the test phase of a run whose
      ctest was not reached or that should be told apart from the sanitizer job.
  tools/ci_timing.py sample --build DIR (--every N | --unity-batch UNITY_CXX) -o FILE
      compiles every N-th test source, or every source of one unity batch of the timed run, of a
      configured tree without unity batches (its compile_commands.json) once, writing "user sys
      wall source" lines: what wtsim_tests, or that batch, costs compiled one by one
      (report --non-unity-sample FILE).
  tools/ci_timing.py report --work DIR [--non-unity-sample FILE] [--doc docs/performance.md]
      the tables from those files: CPU seconds (user + sys, load-independent) and wall seconds
      per phase (Release build, sanitizer build, ctest with the sanitizer job in it), per target
      and the heaviest translation units and tests; with --doc, written into the section
      "## CI wall time" of that page (replacing it, or appended at the end).
"""
import argparse
import collections
import os
import re
import subprocess
import sys
import time

SECTION = "## CI wall time"


def run(args):
    work = os.path.abspath(args.work)
    os.makedirs(work, exist_ok=True)
    src = os.path.join(work, "src")
    if os.path.exists(src):
        sys.exit(f"ci_timing: {src} exists: give an empty --work directory")
    repo = os.path.abspath(args.repo)
    subprocess.run(["git", "clone", "-q", "--no-hardlinks", repo, src], check=True)
    subprocess.run(["git", "-C", src, "checkout", "-q", args.rev], check=True)
    commit = subprocess.run(["git", "-C", src, "rev-parse", "--short", "HEAD"], check=True,
                            capture_output=True, text=True).stdout.strip()
    env = run_env(work, src)
    with open(os.path.join(work, "run_info.txt"), "w") as f:
        f.write(f"commit {commit}\nstart {time.time():.3f}\n")
    with open(os.path.join(work, "ci.log"), "w") as log:
        rc = subprocess.run(["/usr/bin/time", "-f", "%e %U %S", "-o", os.path.join(work, "ci_time.txt"),
                             "bash", ".ci/run"], cwd=src, env=env, stdin=subprocess.DEVNULL,
                            stdout=log, stderr=subprocess.STDOUT).returncode
    with open(os.path.join(work, "run_info.txt"), "a") as f:
        f.write(f"end {time.time():.3f}\nexit {rc}\n")
    print(f"ci_timing: .ci/run exit {rc}; tools/ci_timing.py report --work {args.work}")
    return rc


def run_env(work, src):
    """The environment of a timed CI run: a fresh machine's (no compiler cache or build-tree
    settings of this shell), the caches in DIR, cmake/compile_timer.sh as launcher."""
    env = dict(os.environ)
    for key in ("CCACHE_BASEDIR", "CMAKE_CXX_COMPILER_LAUNCHER", "CMAKE_CXX_LINKER_LAUNCHER",
                "BUILD_DIR", "ASAN_BUILD_DIR", "JOBS", "WTSIM_SANITIZE_BUILD"):
        env.pop(key, None)
    launcher = os.path.join(src, "cmake", "compile_timer.sh")
    env.update(CI="true", CCACHE_DIR=os.path.join(work, "ccache"),
               WTSIM_CACHE_DIR=os.path.join(work, "modal_cache"),
               WTSIM_COMPILE_TIMES=os.path.join(work, "compile_times.txt"),
               CMAKE_CXX_COMPILER_LAUNCHER=launcher, CMAKE_CXX_LINKER_LAUNCHER=launcher)
    return env


def ctest(args):
    work = os.path.abspath(args.work)
    src = os.path.join(work, "src")
    cmd = ["ctest", "--test-dir", os.path.join(src, "build"), "--output-on-failure", "-j2"]
    if args.label_exclude:
        cmd += ["-LE", args.label_exclude]
    with open(os.path.join(work, "ctest.log"), "w") as log:
        rc = subprocess.run(["/usr/bin/time", "-f", "%e %U %S", "-o", os.path.join(work, "ctest_time.txt")] + cmd,
                            env=run_env(work, src), stdin=subprocess.DEVNULL, stdout=log,
                            stderr=subprocess.STDOUT).returncode
    with open(os.path.join(work, "ctest_time.txt"), "a") as f:
        f.write(f"# exit {rc}, ctest {' '.join(cmd[1:])}\n")
    return rc


def sample(args):
    import json
    import shlex
    build = os.path.abspath(args.build)
    entries = sorted((e for e in json.load(open(os.path.join(build, "compile_commands.json")))
                      if "/tests/" in e["file"] and "/Unity/" not in e["file"] and "/tests/sanitize/" not in e["file"]),
                     key=lambda e: e["file"])
    if not entries:
        sys.exit(f"ci_timing: no test sources outside unity batches in {build}/compile_commands.json")
    out = os.path.abspath(args.o)
    if args.unity_batch:
        members = re.findall(r'#include "[^"]*/(tests/[^"]+\.cpp)"', open(args.unity_batch).read())
        chosen = [e for e in entries if any(e["file"].endswith("/" + m) for m in members)]
        header = f"# unity batch {os.path.basename(args.unity_batch)}: {len(members)}"
    else:
        chosen, header = entries[::args.every], f"# of {len(entries)}"
    with open(out, "w") as f:
        f.write(header + "\n")
    for e in chosen:
        parts = shlex.split(e["command"])
        parts[parts.index("-o") + 1] = os.path.join(os.path.dirname(out), "ci_timing_sample.o")
        subprocess.run(["/usr/bin/time", "-f", f"%U %S %e {e['file']}", "-a", "-o", out] + parts,
                       cwd=e["directory"], check=True)
    return 0


def read_compile_times(path, src):
    """Per tree: list of (cpu_s, wall_s, start, end, output relative to the tree)."""
    trees = collections.defaultdict(list)
    with open(path) as f:
        for line in f:
            parts = line.split(maxsplit=5)
            if len(parts) != 6:
                continue
            user, sys_, wall, start, end, output = parts
            rel = os.path.relpath(output.strip(), src)
            tree, _, inner = rel.partition("/")
            trees[tree].append((float(user) + float(sys_), float(wall), float(start), float(end), inner))
    return trees


def target_of(inner):
    if "CMakeScratch" in inner or "CMakeTmp" in inner:
        return "configure checks (try_compile)"
    m = re.search(r"CMakeFiles/([^/]+)\.dir/", inner)
    if m:
        return m.group(1)
    return "link: " + os.path.basename(inner)


def read_ctest_log(path):
    """(name, seconds) of every test in ctest's LastTest.log, and the sanitize test's output."""
    tests, sanitize_out = [], []
    name, in_sanitize = None, False
    with open(path, errors="replace") as f:
        for line in f:
            m = re.match(r"^\d+/\d+ Testing: (.*)$", line)
            if m:
                name = m.group(1)
                in_sanitize = name == "sanitize"
                continue
            m = re.match(r"^Test time =\s*([0-9.]+) sec", line)
            if m and name is not None:
                tests.append((name, float(m.group(1))))
                name, in_sanitize = None, False
                continue
            if in_sanitize and line.startswith("sanitize:"):
                sanitize_out.append(line.strip())
    return tests, sanitize_out


def fmt(x):
    return f"{x:,.0f}".replace(",", " ")


def report(args):
    work = os.path.abspath(args.work)
    src = os.path.join(work, "src")
    info = dict(line.split(maxsplit=1) for line in open(os.path.join(work, "run_info.txt")) if line.strip())
    start = float(info["start"])
    finished = "exit" in info
    if finished:
        wall_total, user_total, sys_total = map(float, open(os.path.join(work, "ci_time.txt")).read().split()[-3:])
        cpu_total = user_total + sys_total
    else:  # a run still going, or stopped by hand: what it did until then
        wall_total, cpu_total = float(info.get("killed", f"{time.time()}").split()[0]) - start, None
    trees = read_compile_times(os.path.join(work, "compile_times.txt"), src)
    log_dir = os.path.join(src, "build", "Testing", "Temporary")
    logs = [os.path.join(log_dir, n) for n in ("LastTest.log", "LastTest.log.tmp") if os.path.exists(os.path.join(log_dir, n))]
    tests, sanitize_out = read_ctest_log(logs[0]) if logs else ([], [])
    builds_end = max(r[3] for rows in trees.values() for r in rows)
    out = [SECTION, "",
           f"One run of `.ci/run` on a fresh clone (commit {info['commit'].strip()}, "
           + (f"exit {info['exit'].strip()}" if finished else f"**not finished**: stopped {wall_total:.0f} s into the run") + ") with an "
           "empty compiler cache and modal cache, timed by `tools/ci_timing.py run --work DIR` and tabulated by "
           "`tools/ci_timing.py report --work DIR --doc docs/performance.md` (the compile and link times come from "
           "cmake/compile_timer.sh as launcher). CPU seconds are user + sys: far steadier than wall seconds on a "
           "shared machine, though contention still inflates them (the same sources compiled in two runs at a "
           "load of about 14 differed by tens of percent), so they are upper bounds for an idle machine; the wall "
           "seconds were measured on whatever load there was, and CPU / 2 is the wall time the phase needs on "
           "2 idle cores.", "",
           "| phase | CPU s | CPU / 2 (s) | measured wall s |", "|---|---:|---:|---:|"]
    build_cpu = 0.0
    names = {"build": "Release build (`build`)", "build-asan": "sanitizer build (`build-asan`)"}
    phase_cpu = []
    for tree in sorted(trees):
        rows = trees[tree]
        cpu = sum(r[0] for r in rows)
        build_cpu += cpu
        phase_cpu.append(cpu)
        wall = max(r[3] for r in rows) - min(r[2] for r in rows)
        done = "" if finished else ", up to the stop"
        out.append(f"| {names.get(tree, tree)}: {len(rows)} compiles and links{done} | {fmt(cpu)} | {fmt(cpu / 2)} | {fmt(wall)} |")
    if finished:
        rest_cpu = cpu_total - build_cpu
        out.append(f"| everything else: configure, ctest (the sanitizer job included) | {fmt(rest_cpu)} | {fmt(rest_cpu / 2)} | "
                   f"{fmt(start + wall_total - builds_end)} (after the last link) |")
        out.append(f"| **total `.ci/run`** | **{fmt(cpu_total)}** | **{fmt(cpu_total / 2)}** | **{fmt(wall_total)}** |")
        aim = 20 * 60  # s, the aim for CI on 2 cores
        cut = max(cpu_total - 2 * aim, 0)
        more = (", more than any one phase of the table above takes" if cut > max(phase_cpu + [rest_cpu]) else "")
        out += ["", f"Against the aim of < 20 min: the run is CPU-bound (its wall time is {wall_total / (cpu_total / 2):.2f}× CPU / 2), "
                    f"so 20 min on 2 cores needs ≈ {fmt(cut)} CPU s less ({100 * cut / cpu_total:.0f} % of the run){more}."]
    else:
        out.append(f"| the run until it was stopped (not finished) | – | – | {fmt(wall_total)} |")
    ctest_time = os.path.join(work, "ctest_time.txt")
    if os.path.exists(ctest_time):
        lines = open(ctest_time).read().splitlines()
        wall, user, sys_ = map(float, [x for x in lines if not x.startswith("#")][-1].split()[-3:])
        note = [x for x in lines if x.startswith("#")]
        out.append(f"| ctest on its own afterwards (`tools/ci_timing.py ctest`; {note[-1][2:] if note else ''}) | "
                   f"{fmt(user + sys_)} | {fmt((user + sys_) / 2)} | {fmt(wall)} |")
    if not finished:
        missing = [n for t, n in (("build-asan", "the sanitizer build"),) if t not in trees] + ([] if tests else ["ctest (the sanitizer job included)"])
        if missing:
            out += ["", "The run was stopped before " + " and ".join(missing) + ": not measured here."]
    out += ["", "Per target (CPU s of its compiles; `link:` rows are the executables' links):", "",
            "| target | " + " | ".join(sorted(trees)) + " |", "|---|" + "---:|" * len(trees)]
    per_target = {tree: collections.Counter() for tree in trees}
    for tree, rows in trees.items():
        for r in rows:
            per_target[tree][target_of(r[4])] += r[0]
    all_targets = sorted(set().union(*per_target.values()), key=lambda t: -sum(per_target[x][t] for x in trees))
    for t in all_targets:
        out.append(f"| {t} | " + " | ".join(fmt(per_target[tree][t]) if t in per_target[tree] else "–" for tree in sorted(trees)) + " |")
    for tree in sorted(trees):
        heaviest = sorted(trees[tree], key=lambda r: -r[0])[:8]
        out += ["", f"Heaviest compiles in `{tree}` (CPU s): " +
                "; ".join(f"{os.path.basename(r[4]).replace('.o', '')} {r[0]:.0f}" for r in heaviest) + "."]
    batch = re.search(r"# unity batch (\S+): (\d+)", open(args.non_unity_sample).read()) if args.non_unity_sample else None
    if batch:
        rows = [line.split(maxsplit=3) for line in open(args.non_unity_sample) if line.strip() and not line.startswith("#")]
        one_by_one = sum(float(r[0]) + float(r[1]) for r in rows)
        name = batch.group(1).removesuffix(".cxx") + ".cxx.o"
        in_batch = [r[0] for r in trees.get("build", []) if r[4].endswith("/" + name)]
        out += ["", f"wtsim_tests' unity batch {batch.group(1)} ({batch.group(2)} test files) with the Release flags: "
                f"{fmt(sum(in_batch)) if in_batch else '?'} CPU s as one batch, {fmt(one_by_one)} CPU s for "
                f"{len(rows)} of its files compiled one by one (`tools/ci_timing.py sample --unity-batch`)."]
    elif args.non_unity_sample:
        rows = [line.split(maxsplit=3) for line in open(args.non_unity_sample) if line.strip() and not line.startswith("#")]
        total = re.search(r"# of (\d+)", open(args.non_unity_sample).read())
        if not total or not rows:
            sys.exit(f"ci_timing: {args.non_unity_sample} is not a finished `sample` output")
        total = int(total.group(1))
        mean = sum(float(r[0]) + float(r[1]) for r in rows) / len(rows)
        unity = per_target.get("build", {}).get("wtsim_tests", 0.0)
        out += ["", f"wtsim_tests without unity batches (`tools/ci_timing.py sample`: {len(rows)} of its {total} sources compiled "
                f"one by one with the Release flags, mean {mean:.1f} CPU s): about {fmt(mean * total)} CPU s, against "
                f"{fmt(unity)} CPU s in unity batches above."]
    test_sum = sum(t for _, t in tests)
    out += [] if not tests else ["", f"ctest: {len(tests)} tests, {fmt(test_sum)} s summed over their own wall times (two at a time; "
            "`sanitize` alone). Longest:", "", "| test | s |", "|---|---:|"]
    for name, t in sorted(tests, key=lambda x: -x[1])[:12]:
        out.append(f"| {name} | {t:.0f} |")
    status = os.path.join(src, "build-asan", "sanitize_logs", "status.txt")
    if os.path.exists(status):
        items = [line.split() for line in open(status) if line.strip()]
        items.sort(key=lambda r: -float(r[0]))
        out += ["", f"Sanitizer job: {len(items)} processes (one per test file and paper case), "
                f"{fmt(sum(float(r[0]) for r in items))} s summed over their wall times; longest: " +
                "; ".join(f"{r[1]} {float(r[0]):.0f} s" for r in items[:10]) + "."]
    if sanitize_out:
        out += ["", "The sanitizer job's own summary (its ctest output):", ""]
        out += [f"    {line}" for line in sanitize_out if re.search(r"took|warmed|unit test cases|clean|FAILED", line)]
    out += ["", notes(per_target.get("build", {}))]
    text = "\n".join(out) + "\n"
    if args.doc:
        page = open(args.doc).read()
        i = page.find("\n" + SECTION + "\n")
        if i >= 0:
            j = page.find("\n## ", i + 1)
            page = page[:i + 1] + text + (page[j:] if j >= 0 else "")
        else:
            page = page.rstrip("\n") + "\n\n" + text
        open(args.doc, "w").write(page)
    else:
        sys.stdout.write(text)


def notes(release):
    """What CI runs and what was done about its time (issue #18, session 6): fixed text, with the
    Release tree's measured numbers filled in."""
    bench = sum(v for k, v in release.items() if "bench_" in k)
    return f"""What runs: `.ci/run` = `scripts/setup.sh` (missing packages; the Release tree `build`, everything
including the Google benchmarks; the sanitizer tree `build-asan`, only wtsim, wtsim_tests and the
canary, in unity batches) and then `ctest -j2`, where the test `sanitize` (tests/sanitize/run.sh:
the instrumented unit tests, one process per test file, two at a time, and a 2 ms run of every
paper case) runs alone (RUN_SERIAL; in a fresh tree ctest starts it after the others, which run
two at a time).

Cut in issue #18 session 6, keeping every check: each `case_run_*` test waits for its
`case_check_*` (ctest `DEPENDS`), which has built the case's modal bases into the shared cache,
instead of building the same bases a second time beside it. Tried and left out: the sanitizer
tree's unity batches for wtsim_tests in the Release tree (`-DWTSIM_UNITY_TESTS=ON`, still an
option): at -O3 the batch compared above took more CPU as one batch than its files one by one, and
being one process it cannot use the second core; precompiled headers (GCC 12) saved only a
fraction of a second on sample sources compiled with and without one (Eigen's front end is a small
part of a Release compile; loading the PCH costs nearly as much) and would make ccache miss without
its PCH sloppiness settings; a unity build of the Release libraries would change the inlining of
the binary whose speed this page reports. The benchmarks (bench/, {fmt(bench)} CPU s of compiles
and links) are built but not run by CI; keeping them built keeps them compiling."""


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--work", required=True)
    r.add_argument("--repo", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    r.add_argument("--rev", default="main")
    q = sub.add_parser("report")
    q.add_argument("--work", required=True)
    q.add_argument("--non-unity-sample")
    q.add_argument("--doc")
    c = sub.add_parser("ctest")
    c.add_argument("--work", required=True)
    c.add_argument("--label-exclude")
    m = sub.add_parser("sample")
    m.add_argument("--build", required=True)
    m.add_argument("--every", type=int, default=9)
    m.add_argument("--unity-batch")
    m.add_argument("-o", required=True)
    args = p.parse_args()
    sys.exit({"run": run, "report": report, "ctest": ctest, "sample": sample}[args.cmd](args))


if __name__ == "__main__":
    main()

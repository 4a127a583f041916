#!/usr/bin/python3
"""Run the bad-input corpus (format: tests/bad_input/README.md) and report failing cases by name.

usage: run_corpus.py WTSIM_EXE [FILTER ...] [--list] [--jobs N] [--cache DIR]
Exit 0 if every case passes, 1 otherwise.
"""
import json
import os
import resource
import shlex
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(HERE))


class Case:
    def __init__(self, name):
        self.name = name
        self.args = None
        self.exit = None
        self.expect = []
        self.reject = []
        self.stdout_json = False
        self.env = {}
        self.mkdir = []
        self.fsize_limit = None
        self.timeout = 30.0
        self.files = {}
        self.setup = []


def parse_case(name, text):
    case = Case(name)
    lines = text.split("\n")
    i = 0
    while i < len(lines) and not lines[i].startswith("=== file:"):
        line = lines[i].strip()
        i += 1
        if not line or line.startswith("#"):
            continue
        key, sep, value = line.partition(":")
        if not sep:
            raise ValueError(f"header line without ':': {line!r}")
        key, value = key.strip(), value.strip()
        if key == "args":
            case.args = shlex.split(value)
        elif key == "exit":
            case.exit = int(value)
        elif key == "expect":
            case.expect.append(value)
        elif key == "reject":
            case.reject.append(value)
        elif key == "stdout_json":
            case.stdout_json = value == "true"
        elif key == "env":
            k, _, v = value.partition("=")
            case.env[k] = v
        elif key == "setup":
            case.setup.append(shlex.split(value))
        elif key == "mkdir":
            case.mkdir.append(value)
        elif key == "fsize_limit":
            case.fsize_limit = int(value)
        elif key == "timeout":
            case.timeout = float(value)
        else:
            raise ValueError(f"unknown directive {key!r}")
    current = None
    body = []
    for line in lines[i:] + ["=== file: <end>"]:
        if line.startswith("=== file:"):
            if current is not None:
                case.files[current] = "\n".join(body)
            current = line[len("=== file:"):].strip()
            body = []
        else:
            body.append(line)
    if case.args is None or case.exit is None:
        raise ValueError("a case needs args: and exit:")
    if not case.expect:
        raise ValueError("a case needs at least one expect: fragment")
    return case


def load_cases():
    cases = []
    for root, _, files in os.walk(HERE):
        for f in files:
            if not f.endswith(".case"):
                continue
            path = os.path.join(root, f)
            name = os.path.relpath(path, HERE)[: -len(".case")]
            with open(path, encoding="utf-8") as fh:
                text = fh.read()
            try:
                cases.append(parse_case(name, text))
            except ValueError as e:
                bad = Case(name)
                bad.parse_error = str(e)
                cases.append(bad)
    return cases


# arguments that make a subcommand's command line complete apart from the probed option
COMPLETE_ARGS = {"spectrum": ["out.nc", "--var", "normal_contact_force"], "mesh": ["rail", "--export", "x.inp"]}


def out_of_range_probes(spec):
    """(label, text) values just outside each bound, NaN for reals, an unknown choice."""
    probes = []
    kind = spec["type"]
    if kind in ("number", "integer"):
        for side in ("min", "max"):
            b = spec.get(side)
            if b is None:
                continue
            v = b["value"]
            if kind == "integer":
                v = int(v) - 1 if side == "min" else int(v) + 1
                if not b["inclusive"]:
                    v = int(b["value"]) if float(b["value"]).is_integer() else v
                probes.append((side, str(v)))
            else:
                if b["inclusive"]:
                    step = abs(v) * 1e-6 if v != 0 else 1e-9
                    v = v - step if side == "min" else v + step
                probes.append((side, repr(float(v))))
        if kind == "number":
            probes.append(("nan", "nan"))
    elif kind == "string" and spec.get("choices"):
        probes.append(("choice", "no_such_choice"))
    return probes


def generated_cases(exe):
    """One case per bound, NaN and choice list of every case key and ranged subcommand option
    (`wtsim config --schema`): the value is refused with the key or option named."""
    out = subprocess.run([exe, "config", "--schema"], capture_output=True, text=True, timeout=30)
    if out.returncode != 0:
        bad = Case("generated/schema")
        bad.parse_error = "wtsim config --schema failed: " + out.stderr
        return [bad]
    schema = json.loads(out.stdout)
    cases = []
    # Every --set is validated on its own and all errors are reported at once, so the case-key
    # probes share one process: each case checks the message line of its own override.
    key_probes = []
    for p in schema["parameters"]:
        # keys of each [[growth.traffic]] entry cannot be given with --set (the entries are an
        # array of tables): their ranges are probed by the growth bad-input test
        if p["key"].startswith("growth.traffic."):
            continue
        for label, text in out_of_range_probes(p):
            value = f'"{text}"' if p["type"] == "string" else text
            key_probes.append((f"generated/{p['key']}/{label}", f"{p['key']}={value}"))
    if key_probes:
        args = [exe, "config", "--show"]
        for _, assignment in key_probes:
            args += ["--set", assignment]
        batch = subprocess.run(args, capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL)
        lines = batch.stderr.split("\n")
        for name, assignment in key_probes:
            c = Case(name)
            prefix = f"--set '{assignment}': error: "
            line = next((l for l in lines if l.startswith(prefix)), None)
            c.batch_result = []
            if batch.returncode != 2:
                c.batch_result.append(f"exit code {batch.returncode}, expected 2")
            if line is None:
                c.batch_result.append(f"no message line starting {prefix!r}")
            elif "expected" not in line or assignment.split("=")[0] not in line:
                c.batch_result.append(f"message line lacks the key or 'expected': {line!r}")
            cases.append(c)
    for o in schema["options"]:
        for label, text in out_of_range_probes(o):
            c = Case(f"generated/{o['command']}{o['option']}/{label}")
            c.args = [o["command"]] + COMPLETE_ARGS.get(o["command"], []) + [o["option"], text]
            c.exit = 2
            c.expect = [o["option"], "expected"] + ([o["case_key"]] if o["case_key"] else [])
            cases.append(c)
    return cases


def substitute(text, work):
    return text.replace("{src}", SRC).replace("{work}", work)


def run_case(exe, cache, case):
    start = time.monotonic()
    name, problems, output = run_case_once(exe, cache, case)
    return name, problems, output, time.monotonic() - start


def run_case_once(exe, cache, case):
    if hasattr(case, "batch_result"):
        return case.name, case.batch_result, ""
    if hasattr(case, "parse_error"):
        return case.name, ["malformed case: " + case.parse_error], ""
    with tempfile.TemporaryDirectory(prefix="wtsim_bad_") as work:
        for d in case.mkdir:
            os.makedirs(os.path.join(work, d), exist_ok=True)
        for fname, content in case.files.items():
            path = os.path.join(work, fname)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(substitute(content, work))
        env = dict(os.environ)
        env["WTSIM_CACHE_DIR"] = cache
        for k, v in case.env.items():
            env[k] = substitute(v, work)
        args = [substitute(a, work) for a in case.args]
        limit = case.fsize_limit

        def preexec():
            if limit is not None:
                resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

        for cmd in case.setup:
            cmd = [exe if i == 0 and w == "wtsim" else substitute(w, work) for i, w in enumerate(cmd)]
            pre = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True, errors="replace",
                                 timeout=case.timeout, stdin=subprocess.DEVNULL)
            if pre.returncode != 0:
                return case.name, [f"setup command {' '.join(cmd)} failed ({pre.returncode})"], pre.stderr
        try:
            proc = subprocess.run([exe] + args, cwd=work, env=env, capture_output=True, text=True,
                                  errors="replace", timeout=case.timeout,
                                  preexec_fn=preexec if limit is not None else None,
                                  stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            return case.name, [f"timed out after {case.timeout} s"], ""
        output = proc.stdout + proc.stderr
        problems = []
        if proc.returncode != case.exit:
            problems.append(f"exit code {proc.returncode}, expected {case.exit}")
        for frag in case.expect:
            if substitute(frag, work) not in output:
                problems.append(f"missing fragment {frag!r}")
        for frag in case.reject:
            if substitute(frag, work) in output:
                problems.append(f"unwanted fragment {frag!r}")
        if case.stdout_json:
            try:
                json.loads(proc.stdout)
            except ValueError as e:
                problems.append(f"stdout is not JSON ({e})")
        return case.name, problems, output.replace(work, "{work}")


def main(argv):
    exe = None
    filters = []
    list_only = False
    jobs = min(4, os.cpu_count() or 1)
    cache = None
    it = iter(argv[1:])
    for a in it:
        if a == "--list":
            list_only = True
        elif a == "--jobs":
            jobs = int(next(it))
        elif a == "--cache":
            cache = next(it)
        elif exe is None:
            exe = os.path.abspath(a)
        else:
            filters.append(a)
    if exe is None:
        print(__doc__, file=sys.stderr)
        return 2
    if cache is None:
        cache = os.path.join(os.path.dirname(exe), "modal_cache")
    cases = load_cases() + generated_cases(exe)
    if filters:
        cases = [c for c in cases if any(f in c.name for f in filters)]
    cases.sort(key=lambda c: c.name)
    if list_only:
        for c in cases:
            print(c.name)
        return 0
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(lambda c: run_case(exe, cache, c), cases))
    failed = [(n, p, o) for n, p, o, _ in results if p]
    slowest = sorted(results, key=lambda r: -r[3])[:5]
    print("slowest: " + ", ".join(f"{n} {t:.1f} s" for n, _, _, t in slowest))
    for name, problems, output in failed:
        print(f"FAIL {name}: " + "; ".join(problems))
        for line in output.strip().split("\n")[-6:]:
            print(f"    | {line}")
    print(f"bad-input corpus: {len(cases) - len(failed)} of {len(cases)} cases passed")
    if failed:
        print("failing cases: " + " ".join(n for n, _, _ in failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

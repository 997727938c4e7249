#!/usr/bin/env python3
"""fuzzrun.py -- runs the libFuzzer targets of tests/fuzz and sorts what they find.

    fuzzrun.py smoke    --manifest M --target T --runs N --seconds S --work DIR
    fuzzrun.py campaign --manifest M [--target T]... --seconds S --jobs N --out DIR [--minimize]
    fuzzrun.py triage   --manifest M --target T FILE...

The manifest (<build>/tests/fuzz/targets.json, written by tests/fuzz/CMakeLists.txt) names each
target's binary, seed folder, dictionary and input size limit, the source tree and the folder of
known open findings (tests/fuzz/found/<target>/).

Every crashing input is replayed once and given a signature: the escaped exception or failed
check with numbers and quoted text blanked; the sanitizer's error and the innermost source line
in decas' code (for a leak: where the memory was allocated); for a timeout, out-of-memory or
stack overflow, the outer part of the call chain in decas' code (where the input stops varies). Inputs with the signature of a
file in found/<target>/ are known open defects; any other signature is a new finding.

smoke (the CTest test fuzz.smoke.<target>): a bounded, reproducible run from the seeds (one
process, seed 1, a fresh corpus; it stops at the first crash); fails on any new signature, or when
the fuzzer itself fails. Known open findings are listed and do not fail the test.
campaign (scripts/fuzz): a long run per target into a persistent corpus; prints the statistics
and every signature found, new or known, with its smallest input (--minimize: the smallest
input of each new signature shrunk with -minimize_crash).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

REPLAY_TIMEOUT_S = 10  # libFuzzer -timeout: an input running longer is a timeout finding
KNOWN_TIMEOUT_S = 3    # replaying the known findings of found/
RSS_LIMIT_MB = 2048


def load_manifest(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def libfuzzer_options(target, timeout=REPLAY_TIMEOUT_S):
    options = [f"-timeout={timeout}", f"-rss_limit_mb={RSS_LIMIT_MB}", f"-max_len={target['max_len']}"]
    if target.get("dict"):
        options.append(f"-dict={target['dict']}")
    return options


def replay(binary, path, timeout=REPLAY_TIMEOUT_S):
    """Runs one input once; returns (exit status, output)."""
    command = [binary, f"-timeout={timeout}", f"-rss_limit_mb={RSS_LIMIT_MB}", str(path)]
    try:
        done = subprocess.run(command, capture_output=True, text=True, errors="replace",
                              timeout=timeout * 3 + 30)
    except subprocess.TimeoutExpired:
        return -1, "ERROR: libFuzzer: timeout (the replay itself hung)"
    return done.returncode, done.stdout + done.stderr


def blank(text):
    """The part of a message that names the defect, not the input: first line, quoted text and
    numbers blanked."""
    text = text.splitlines()[0] if text else ""
    text = re.sub(r"'[^']*'", "'_'", text)
    text = re.sub(r'"[^"]*"', '"_"', text)
    return re.sub(r"\d+", "N", text).strip()


def relative(path, source_root):
    return os.path.relpath(path, source_root) if path.startswith(source_root + "/") else path


FRAME = re.compile(r"#\d+ 0x[0-9a-f]+ in (.+?) (/\S+?):(\d+)(?::\d+)?$")
TIMEOUT_CHAIN_DEPTH = 6


def short_function(name):
    name = name.replace("(anonymous namespace)::", "").replace("decas::", "")
    return re.sub(r"\(.*$", "", name)


def project_frames(lines, start, source_root):
    """(file:line, function) of the stack frames at or after lines[start] in decas' code (not
    the fuzz harness), innermost first, up to the end of that stack."""
    frames = []
    for line in lines[start:]:
        line = line.strip()
        if frames and not line.startswith("#"):
            break
        m = FRAME.search(line)
        if m and m.group(2).startswith(source_root + "/") and "/tests/fuzz/" not in m.group(2):
            frames.append((f"{relative(m.group(2), source_root)}:{m.group(3)}", short_function(m.group(1))))
    return frames


def project_frame(lines, start, source_root):
    """The innermost frame in decas' code: where an allocation or bad access happened."""
    frames = project_frames(lines, start, source_root)
    return f"{frames[0][0]} ({frames[0][1]})" if frames else "no frame in decas code"


def call_chain(lines, start, source_root):
    """A timeout, out-of-memory or stack overflow stops the input anywhere inside the loop or
    recursion that runs away: its signature is the outer, stable part of the call chain, from
    the entry point inwards (a recursion counts once)."""
    names = []
    for _, function in reversed(project_frames(lines, start, source_root)):
        if not names or names[-1] != function:
            names.append(function)
    return " > ".join(names[:TIMEOUT_CHAIN_DEPTH]) if names else "no frame in decas code"


def signature(status, output, source_root):
    """What an input's replay says is wrong, or None when it runs clean."""
    lines = output.splitlines()
    for line in lines:
        if line.startswith("decas fuzz finding: "):
            return "finding: " + blank(line[len("decas fuzz finding: "):])
    for line in lines:
        m = re.search(r"(/\S+?):(\d+):\d+: runtime error: (.*)$", line)
        if m:
            return f"ubsan: {relative(m.group(1), source_root)}:{m.group(2)}: {blank(m.group(3))}"
    for i, line in enumerate(lines):
        m = re.search(r"ERROR: AddressSanitizer: ([\w-]+)", line)
        if m and m.group(1) == "stack-overflow":  # deep recursion: it may stop in any callee
            return f"asan stack-overflow in {call_chain(lines, i, source_root)}"
        if m:
            return f"asan {m.group(1)} at {project_frame(lines, i, source_root)}"
        if "ERROR: LeakSanitizer: detected memory leaks" in line:
            return f"leak allocated at {project_frame(lines, i, source_root)}"
        for kind in ("timeout", "out-of-memory"):
            if f"ERROR: libFuzzer: {kind}" in line:
                return f"{kind} in {call_chain(lines, i, source_root)}"
        if "ERROR: libFuzzer: deadly signal" in line:
            return f"deadly signal at {project_frame(lines, i, source_root)}"
    if status == 0:
        return None
    return f"failure with exit status {status}"


def known_findings(manifest, name):
    """Signatures of the open findings in found/<name>/; notes the ones that no longer fail."""
    known = {}
    folder = Path(manifest["found"]) / name
    binary = manifest["targets"][name]["binary"]
    for path in sorted(folder.glob("*")) if folder.is_dir() else []:
        # A short timeout: a known slow input needs only to be seen running away.
        sig = signature(*replay(binary, path, KNOWN_TIMEOUT_S), manifest["source_root"])
        if sig is None:
            print(f"  note: {path} runs clean now: fixed? move it to regressions/{name}/")
        else:
            known.setdefault(sig, []).append(path)
    return known


def triage(manifest, name, paths):
    """{signature: [paths, smallest first]} of the inputs that still fail."""
    binary = manifest["targets"][name]["binary"]
    groups, clean = {}, []
    for path in paths:
        sig = signature(*replay(binary, path), manifest["source_root"])
        if sig is None:
            clean.append(path)
        else:
            groups.setdefault(sig, []).append(Path(path))
    for paths_of_sig in groups.values():
        paths_of_sig.sort(key=lambda p: (p.stat().st_size, p.name))
    return groups, clean


def preview(path, limit=160):
    data = Path(path).read_bytes()[:limit]
    return data.decode("utf-8", errors="backslashreplace").encode("unicode_escape").decode("ascii")


STAT = re.compile(r"^#(\d+):?\s.*?cov: (\d+).*?corp: (\d+)")


def last_stats(log_text, elapsed):
    """(inputs executed, coverage, corpus size, exec/s) from the last libFuzzer status line; the
    rate is counted here (fork mode prints 0)."""
    found = None
    for line in log_text.splitlines():
        m = STAT.search(line)
        if m:
            found = tuple(int(g) for g in m.groups())
    return found + (round(found[0] / max(elapsed, 1e-3)),) if found else None


def run_fuzzer(target, extra, corpus, artifacts, log_path, seconds):
    command = [target["binary"], *extra, "-ignore_crashes=1", "-ignore_timeouts=1", "-ignore_ooms=1",
               f"-max_total_time={seconds}", *libfuzzer_options(target),
               f"-artifact_prefix={artifacts}/", str(corpus), target["seeds"]]
    print("  $ " + " ".join(command), flush=True)
    started = time.monotonic()
    with open(log_path, "w", encoding="utf-8", errors="replace") as log:
        status = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT,
                                timeout=seconds * 2 + 300).returncode
    elapsed = time.monotonic() - started
    return status, elapsed, Path(log_path).read_text(encoding="utf-8", errors="replace")


def print_groups(groups, known):
    new = 0
    for sig, paths in sorted(groups.items()):
        state = "known (found/)" if sig in known else "NEW"
        new += sig not in known
        print(f"  [{state}] {sig}\n      {len(paths)} input(s); smallest {paths[0]} "
              f"({paths[0].stat().st_size} bytes): {preview(paths[0])}")
    return new


def smoke(args):
    manifest = load_manifest(args.manifest)
    name, target = args.target, manifest["targets"][args.target]
    work = Path(args.work)
    if work.exists():
        subprocess.run(["rm", "-rf", str(work)], check=True)
    (work / "corpus").mkdir(parents=True)
    (work / "artifacts").mkdir()
    known = known_findings(manifest, name)
    # One process, a fixed seed, a fresh corpus: the same inputs on every run of the same build,
    # so CI does not pass or fail by chance (fork mode's scheduling made it vary).
    shutil.rmtree(work / "corpus", ignore_errors=True)
    (work / "corpus").mkdir(parents=True)
    status, elapsed, log = run_fuzzer(target, [f"-runs={args.runs}", "-seed=1"], work / "corpus",
                                      work / "artifacts", work / "log", args.seconds)
    stats = last_stats(log, elapsed)
    seeds = len(list(Path(target["seeds"]).glob("*")))
    if stats:
        print(f"fuzz smoke {name}: {stats[0]} inputs in {elapsed:.0f} s ({stats[3]} exec/s), "
              f"coverage {stats[1]}, corpus {stats[2]} from {seeds} seeds")
    artifacts = sorted((work / "artifacts").glob("*"))
    groups, clean = triage(manifest, name, artifacts)
    for path in clean:
        print(f"  warning: {path} did not fail again when replayed (a timeout on a busy machine?)")
    new = print_groups(groups, known)
    if new:
        print(f"fuzz smoke {name}: {new} new finding(s); inputs in {work / 'artifacts'}. "
              f"Copy the smallest of each into tests/fuzz/found/{name}/ and report it.")
        return 1
    if status != 0 and not artifacts:
        print("\n".join(log.splitlines()[-40:]))
        print(f"fuzz smoke {name}: libFuzzer failed (status {status}) without a crash input")
        return 1
    if not stats:
        print(f"fuzz smoke {name}: no libFuzzer statistics in {work / 'log'}")
        return 1
    if groups:
        print(f"fuzz smoke {name}: only known open findings (tests/fuzz/found/{name}/)")
    return 0


def minimize(binary, path, sig, source_root):
    out = path.with_name("minimized-" + path.name)
    subprocess.run([binary, "-minimize_crash=1", "-runs=20000", f"-timeout={REPLAY_TIMEOUT_S}",
                    f"-exact_artifact_path={out}", str(path)],
                   capture_output=True, timeout=600)
    if out.exists() and signature(*replay(binary, out), source_root) == sig:
        return out
    return None


def campaign(args):
    manifest = load_manifest(args.manifest)
    names = args.target or sorted(manifest["targets"])
    out = Path(args.out)
    summary = []
    for name in names:
        if name not in manifest["targets"]:
            sys.exit(f"fuzzrun: unknown target {name}; targets: {' '.join(sorted(manifest['targets']))}")
        target = manifest["targets"][name]
        corpus, crashes, logs = out / "fuzz-corpus" / name, out / "fuzz-crashes" / name, out / "fuzz-logs"
        for folder in (corpus, crashes, logs):
            folder.mkdir(parents=True, exist_ok=True)
        before = set(crashes.glob("*"))
        print(f"fuzz {name}: {args.seconds} s, {args.jobs} job(s), corpus {corpus} "
              f"({len(list(corpus.glob('*')))} inputs), crashes to {crashes}", flush=True)
        status, elapsed, log = run_fuzzer(target, [f"-fork={args.jobs}"], corpus, crashes,
                                          logs / f"{name}.log", args.seconds)
        stats = last_stats(log, elapsed)
        if stats:
            print(f"  ran {stats[0]} inputs in {elapsed:.0f} s: {stats[3]} exec/s, coverage {stats[1]}, "
                  f"corpus {len(list(corpus.glob('*')))}")
        else:
            print(f"  no statistics (status {status}); see {logs / (name + '.log')}")
        added = sorted(set(crashes.glob("*")) - before)
        artifacts = sorted(p for p in crashes.glob("*") if not p.name.startswith("minimized-"))
        known = known_findings(manifest, name)
        groups, clean = triage(manifest, name, artifacts)
        print(f"  {len(added)} new crash input(s) this run, {len(artifacts)} in {crashes}; "
              f"{len(clean)} no longer fail")
        new = print_groups(groups, known)
        if args.minimize:  # the known findings have their small inputs in found/ already
            for sig, paths in sorted((sig, paths) for sig, paths in groups.items() if sig not in known):
                small = minimize(target["binary"], paths[0], sig, manifest["source_root"])
                if small:
                    print(f"  minimised: {small} ({small.stat().st_size} bytes): {preview(small)}")
        summary.append((name, stats, len(groups), new))
    print("\nfuzz summary: target, inputs, exec/s, signatures (new)")
    for name, stats, count, new in summary:
        inputs, rate = (stats[0], stats[3]) if stats else ("?", "?")
        print(f"  {name:10} {inputs:>10} {rate:>7}  {count} ({new} new)")
    return 0


def triage_command(args):
    manifest = load_manifest(args.manifest)
    known = known_findings(manifest, args.target)
    groups, clean = triage(manifest, args.target, [Path(p) for p in args.files])
    for path in clean:
        print(f"  runs clean: {path}")
    print_groups(groups, known)
    return 0


def use_symbolizer():
    """The sanitizers need llvm-symbolizer for file:line in their reports (the signatures);
    Debian installs it as llvm-symbolizer-14."""
    if "ASAN_SYMBOLIZER_PATH" not in os.environ:
        found = shutil.which("llvm-symbolizer-14") or shutil.which("llvm-symbolizer")
        if found:
            os.environ["ASAN_SYMBOLIZER_PATH"] = found
            os.environ.setdefault("UBSAN_SYMBOLIZER_PATH", found)


def main():
    use_symbolizer()
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    s = sub.add_parser("smoke")
    s.add_argument("--manifest", required=True)
    s.add_argument("--target", required=True)
    s.add_argument("--runs", type=int, required=True)
    s.add_argument("--seconds", type=int, required=True)
    s.add_argument("--work", required=True)
    c = sub.add_parser("campaign")
    c.add_argument("--manifest", required=True)
    c.add_argument("--target", action="append")
    c.add_argument("--seconds", type=int, default=600)
    c.add_argument("--jobs", type=int, default=1)
    c.add_argument("--out", required=True)
    c.add_argument("--minimize", action="store_true")
    t = sub.add_parser("triage")
    t.add_argument("--manifest", required=True)
    t.add_argument("--target", required=True)
    t.add_argument("files", nargs="+")
    args = parser.parse_args()
    return {"smoke": smoke, "campaign": campaign, "triage": triage_command}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())

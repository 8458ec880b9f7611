#!/usr/bin/env python3
"""Writes the seed files of the fuzz corpora (tests/fuzz/corpus/NAME/seed-*) from the models, the
test data and the error cases, adapted to what each harness reads (docs/FUZZING.md). Findings
(corpus/NAME/finding-*) are never touched. Run it again when those inputs change:
    tests/fuzz/make_seed_corpus.py
"""
import hashlib
import json
import random
import re
from pathlib import Path

FUZZ = Path(__file__).resolve().parent
ROOT = FUZZ.parent.parent
CORPUS = FUZZ / "corpus"


def clear_seeds(name):
    d = CORPUS / name
    d.mkdir(parents=True, exist_ok=True)
    for f in d.glob("seed-*"):
        f.unlink()
    return d


def seed_name(path):
    return "seed-" + str(path.relative_to(ROOT)).replace("/", "_")


def urdf_seeds():
    """URDF text behind 8 choice bytes (fuzz_urdf_chain.cpp): a few choices for each file."""
    out = clear_seeds("urdf_chain")
    files = sorted(ROOT.glob("models/**/*.urdf")) + sorted(ROOT.glob("tests/data/*.urdf"))
    files += sorted(ROOT.glob("tests/error/cases/*.urdf")) + [ROOT / "tests/golden/hostile_names.urdf"]
    for path in files:
        text = path.read_bytes()
        links = sorted(set(re.findall(rb'<link\s+name="([^"]*)"', text)))
        rng = random.Random(path.name)
        variants = [bytes(8)]
        if b"l_sole" in links and b"r_sole" in links:  # the shipped HOAP-3 chains
            i, j = links.index(b"l_sole"), links.index(b"r_sole")
            variants += [bytes([i, j, 0, 0, 0, 0, 0, 0]), bytes([i, j, 1, 0, 0, 0, 0, 0])]
        variants += [bytes(rng.randrange(256) for _ in range(8)) for _ in range(2)]
        for k, prefix in enumerate(variants):
            (out / f"{seed_name(path)}.{k}").write_bytes(prefix + text)


def without_comment_lines(text):
    return "".join(l for l in text.splitlines(True) if not l.lstrip().startswith("#"))


def problem_seeds():
    """Problem files with model.urdf relative to the source tree (fuzz_problem.cpp)."""
    out = clear_seeds("problem")
    files = sorted(ROOT.glob("models/**/*.yaml")) + sorted(ROOT.glob("tests/data/*.yaml"))
    files += sorted(ROOT.glob("tests/error/cases/*.yaml"))
    files += sorted(ROOT.glob("tests/runtime/problem/problems/*.yaml"))
    for path in files:
        text = without_comment_lines(path.read_text(encoding="utf-8", errors="surrogateescape"))

        def rebase(m):
            target = (path.parent / m.group(2)).resolve()
            try:
                return m.group(1) + str(target.relative_to(ROOT))
            except ValueError:
                return m.group(0)

        text = re.sub(r"(urdf:\s*)([^\s#]+)", rebase, text)
        (out / seed_name(path)).write_bytes(text.encode("utf-8", errors="surrogateescape"))


def trajectory_seeds():
    """Trajectory files with model.urdf relative to tests/error/cases (fuzz_trajectory.cpp)."""
    out = clear_seeds("trajectory")
    cases = ROOT / "tests/error/cases"
    files = sorted(cases.glob("*.json")) + sorted(ROOT.glob("tests/aot/*.json"))
    files += sorted(ROOT.glob("models/**/*.json"))
    for path in files:
        raw = path.read_bytes()
        if path.parent == cases:  # as they are: their model.urdf is relative to cases already
            (out / seed_name(path)).write_bytes(raw)
            continue
        doc = json.loads(raw)
        model = doc.get("model") if isinstance(doc, dict) else None
        if isinstance(model, dict) and isinstance(model.get("urdf"), str):
            target = (path.parent / model["urdf"]).resolve()
            model["urdf"] = str(Path("../../..") / target.relative_to(ROOT)) if target.exists() else model["urdf"]
        text = json.dumps(doc, separators=(",", ":"), ensure_ascii=False)
        (out / seed_name(path)).write_bytes(text.encode("utf-8", errors="surrogateescape"))
    # A walk of two steps (its continuity is checked across them), from the valid trajectory.
    step = json.loads((cases / "traj_valid.json").read_bytes())
    walk = {"format": "safemotion-walk/1", "steps": [step, step]}
    (out / "seed-walk-two-steps.json").write_text(json.dumps(walk, separators=(",", ":")))


CSV_HEADER = ("seed,method,cost_function,status,converged,cost,iterations,solve_seconds,"
              "run_seconds,certified,worst_violation,worst_constraint")
SETTINGS = {"problem_file": "models/hoap3/step5cm.yaml", "method": "safe", "cost": "time",
            "runs": 4, "problem": {"duration": [0.2, 2.0], "seed": 1}}


def results_seeds():
    """Multi-start and sweep results files (fuzz_results_csv.cpp)."""
    out = clear_seeds("results_csv")
    head = "# safemotion-multistart/1 " + json.dumps(SETTINGS, separators=(",", ":")) + "\n"
    head += CSV_HEADER + "\n"
    rows = [
        "1,safe,time,solved_stalled,1,0.047732763961533031,53,2.44675,2.46796,1,"
        "-1.1067089621619175e-05,qd_max[l_hip_pitch]",
        "2,safe,time,not_certified,1,0.05,40,2.1,2.2,0,1e-3,\"zmp[x], upper\"",
        "3,safe,time,crashed: signal 9,0,,0,0,0.5,0,,",
        "3,safe,time,infeasible,0,,500,9.5,9.6,0,,",
        "4,safe,time,\"error: a \"\"quoted\"\" message, with a comma\",0,,0,0,0.01,0,,",
    ]
    (out / "seed-complete.csv").write_text(head + "\n".join(rows) + "\n")
    (out / "seed-partial-last-line.csv").write_text(head + rows[0] + "\n" + rows[1][:30])
    (out / "seed-comments.csv").write_text(head + "# a comment\n" + rows[2] + "\n\n" + rows[3] + "\n")
    (out / "seed-header-only.csv").write_text(head)
    (out / "seed-seed-twice.csv").write_text(head + rows[0] + "\n" + rows[0] + "\n")
    # safeplan sweep's runs.csv: the same rows after a grid point's index.
    sweep = "# safemotion-sweep/1 " + json.dumps(SETTINGS, separators=(",", ":")) + "\n"
    sweep += "point," + CSV_HEADER + "\n"
    (out / "seed-sweep.csv").write_text(
        sweep + "".join(f"{i % 3},{row}\n" for i, row in enumerate(rows)))
    (out / "seed-sweep-bad-point.csv").write_text(sweep + "x1," + rows[0] + "\n")


def cache_entry(key, blobs):
    text = f"safemotion-kernel-cache/1\nkey {key}\nblobs {len(blobs)}\n".encode()
    for b in blobs:
        text += f"size {len(b)} hash {hashlib.sha256(b).hexdigest()}\n".encode()
    return text + b"end\n" + b"".join(blobs)


def cache_seeds():
    """Kernel cache entries for the key fuzzkey (fuzz_kernel_cache.cpp)."""
    out = clear_seeds("kernel_cache")
    elf = b"\x7fELF\x02\x01\x01" + bytes(9) + b"object code"
    (out / "seed-one-blob").write_bytes(cache_entry("fuzzkey", [elf]))
    (out / "seed-three-blobs").write_bytes(cache_entry("fuzzkey", [elf, b"", b"end\nsize 3\n"]))
    (out / "seed-other-key").write_bytes(cache_entry("otherkey", [elf]))
    (out / "seed-truncated").write_bytes(cache_entry("fuzzkey", [elf, elf])[:-5])
    (out / "seed-trailing").write_bytes(cache_entry("fuzzkey", [elf]) + b"x")


if __name__ == "__main__":
    urdf_seeds()
    problem_seeds()
    trajectory_seeds()
    results_seeds()
    cache_seeds()
    for d in sorted(CORPUS.iterdir()):
        print(f"{d.name}: {len(list(d.iterdir()))} files")

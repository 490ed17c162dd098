#!/usr/bin/env python3
"""Runs preCICE's own tutorial solvers once on preCICE and once on Tether's compatibility layer,
with the tutorials' configurations unchanged, and compares every file the runs write.

    side_by_side.py --precice PREFIX --tutorials DIR --tether-build BUILD --workdir DIR
                    [--pyprecice DIR] [--precice-source SRC] [CASE...]

PREFIX is a preCICE installation (PREFIX/lib/cmake/precice), DIR a checkout of
github.com/precice/tutorials, BUILD Tether's build folder; --pyprecice a folder with preCICE's
Python bindings built against PREFIX (`import precice`) enables the Python solvers' cases, which
run on Tether through the `precice` alias package of build/python/precice-compat; --precice-source
preCICE's source tree enables its solverdummies (C++ pair, C with Fortran). Each case's solvers are built twice
(find_package(precice) finds preCICE, then adapters/precice-compat) and run pairwise in the case
folder. Compared: the iterations of every window (precice-*-iterations.log), the convergence
residuals (precice-*-convergence.log) up to the first window whose iterations differ, the watch
points, and the solvers' own output files (every number in them). A third run on preCICE with the
solvers built for debugging (-O0 instead of Release) is the control: it shows how far round-off
alone moves preCICE's own results on the case. Prints one table row per case and exits non-zero
if a run fails; differences are reported, not judged.

First, the corpus check: every precice-config.xml of the tutorials checkout through
`tether validate`; all must be accepted (--corpus-only stops there).
"""
import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import time

PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
ELASTIC_TUBE = [
    ("fluid-cpp", ["./build/FluidSolver", "../precice-config.xml"]),
    ("solid-cpp", ["./build/SolidSolver", "../precice-config.xml"]),
]


def with_imvj(restart):
    """The tutorial's configuration with its IQN-ILS replaced by an IQN-IMVJ on the same data
    with IMVJ's defaults (`restart`: an <imvj-restart-mode> element, or none for RS-SVD): a
    variant of ours, to compare the IMVJ implementations, not one of the tutorials."""
    def transform(xml):
        start = xml.index("<acceleration:IQN-ILS>")
        end = xml.index("</acceleration:IQN-ILS>") + len("</acceleration:IQN-ILS>")
        data = "".join(re.findall(r"<data [^>]*/>\s*", xml[start:end]))
        return (xml[:start] + "<acceleration:IQN-IMVJ>\n      " + data + restart +
                "</acceleration:IQN-IMVJ>" + xml[end:])
    return transform


ELASTIC_TUBE_PYTHON = [
    ("fluid-python", [PYTHON, "./FluidSolver.py", "../precice-config.xml"]),
    ("solid-python", [PYTHON, "./SolidSolver.py", "../precice-config.xml"]),
]
ELASTIC_TUBE_MIXED = [ELASTIC_TUBE[0], ELASTIC_TUBE_PYTHON[1]]
OSCILLATOR = [
    ("mass-left-python", [PYTHON, "../solver-python/oscillator.py", "Mass-Left"]),
    ("mass-right-python", [PYTHON, "../solver-python/oscillator.py", "Mass-Right"]),
]
RESONANT_CIRCUIT = [
    ("capacitor-python", [PYTHON, "capacitor.py"]),
    ("coil-python", [PYTHON, "coil.py"]),
]
# preCICE's own solverdummies (its repository's examples/solverdummies, --precice-source): both
# run in the folder of the configuration, whose sockets meet in the working directory.
SOLVERDUMMIES_CPP = [(".", ["./cpp/build/solverdummy", "precice-config.xml", "SolverOne"]),
                     (".", ["./cpp/build/solverdummy", "precice-config.xml", "SolverTwo"])]
SOLVERDUMMIES_C_FORTRAN = [(".", ["./c/build/solverdummy", "precice-config.xml", "SolverOne"]),
                           (".", ["./fortran/build/solverdummy", "precice-config.xml",
                                  "SolverTwo"])]
SOURCE_CASES = {"solverdummies-cpp": ["cpp"], "solverdummies-c-fortran": ["c", "fortran"]}
PYTHON_CASES = {"elastic-tube-1d-python", "elastic-tube-1d-mixed", "oscillator",
                "oscillator-overlap", "resonant-circuit"}

# case: (tutorial folder, [(participant folder, command)], configuration variant or None)
CASES = {
    "solverdummies-cpp": ("examples/solverdummies", SOLVERDUMMIES_CPP, None),
    "solverdummies-c-fortran": ("examples/solverdummies", SOLVERDUMMIES_C_FORTRAN, None),
    "elastic-tube-1d-python": ("elastic-tube-1d", ELASTIC_TUBE_PYTHON, None),
    "elastic-tube-1d-mixed": ("elastic-tube-1d", ELASTIC_TUBE_MIXED, None),
    "oscillator": ("oscillator", OSCILLATOR, None),
    "oscillator-overlap": ("oscillator-overlap", OSCILLATOR, None),
    "resonant-circuit": ("resonant-circuit", RESONANT_CIRCUIT, None),
    "elastic-tube-1d": ("elastic-tube-1d", ELASTIC_TUBE, None),
    "elastic-tube-1d-imvj-rs-svd": ("elastic-tube-1d", ELASTIC_TUBE, with_imvj("")),
    "elastic-tube-1d-imvj-no-restart": (
        "elastic-tube-1d", ELASTIC_TUBE, with_imvj('<imvj-restart-mode type="no-restart"/>\n    ')),
}
NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def build(folder, package_dir, env, build_type):
    generator = ["-G", "Ninja"] if shutil.which("ninja") else []
    subprocess.run(["cmake", "-S", folder, "-B", os.path.join(folder, "build"), *generator,
                    f"-DCMAKE_BUILD_TYPE={build_type}", f"-Dprecice_DIR={package_dir}"],
                   check=True, stdout=subprocess.DEVNULL, env=env)
    subprocess.run(["cmake", "--build", os.path.join(folder, "build")], check=True,
                   stdout=subprocess.DEVNULL, env=env)


def run_case(name, sources, workdir, backend, package_dir, env, build_type):
    tutorial, participants, variant = CASES[name]
    case = os.path.join(workdir, backend, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(sources, tutorial), case)
    if variant:
        config = os.path.join(case, "precice-config.xml")
        with open(config) as f:
            xml = variant(f.read())
        with open(config, "w") as f:
            f.write(xml)
    for folder in SOURCE_CASES.get(name, [f for f, _ in participants]):
        if os.path.exists(os.path.join(case, folder, "CMakeLists.txt")):
            build(os.path.join(case, folder), package_dir, env, build_type)
    start = time.time()
    processes = []
    for i, (folder, command) in enumerate(participants):
        log = open(os.path.join(case, folder, f"run-{i}.log"), "w")
        processes.append(subprocess.Popen(command, cwd=os.path.join(case, folder), stdout=log,
                                          stderr=subprocess.STDOUT, env=env))
    failed = False
    for p in processes:
        try:
            failed |= p.wait(timeout=600) != 0
        except subprocess.TimeoutExpired:
            p.kill()
            failed = True
    for p in processes:
        if p.poll() is None:
            p.kill()
    return case, time.time() - start, failed


def table(path):
    """Rows of a preCICE-style table (header line, then whitespace-separated numbers)."""
    with open(path) as f:
        lines = [line.split() for line in f.read().splitlines()[1:] if line.strip()]
    return [[float(x) for x in row] for row in lines]


def relative_difference(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


def numbers(path):
    with open(path, errors="replace") as f:
        return [float(x) for x in NUMBER.findall(f.read())]


def compare(reference, candidate):
    """Per-case summary of what differs between the two run folders."""
    out = {}
    def logs(kind):
        return sorted(glob.glob(os.path.join(reference, "**", f"precice-*-{kind}.log"),
                                recursive=True))
    iterations = logs("iterations")
    for ref in iterations:
        mine = ref.replace(reference, candidate, 1)
        a, b = table(ref), table(mine) if os.path.exists(mine) else []
        key = os.path.basename(ref)
        equal = sum(1 for x, y in zip(a, b) if x[2] == y[2])
        first = next((int(x[0]) for x, y in zip(a, b) if x[2] != y[2]), None)
        out[key] = {"windows": len(a), "windows-tether": len(b), "equal-iterations": equal,
                    "first-difference": first, "total": int(a[-1][1]) if a else 0,
                    "total-tether": int(b[-1][1]) if b else 0,
                    "rows-equal": a == b}
        out["first-difference"] = first if "first-difference" not in out else out[
            "first-difference"]
    for ref in logs("convergence"):
        mine = ref.replace(reference, candidate, 1)
        a, b = table(ref), table(mine) if os.path.exists(mine) else []
        # The first iteration whose residuals differ by more than 1e-6 (relative).
        apart = None
        for x, y in zip(a, b):
            if x[:2] != y[:2] or any(relative_difference(p, q) > 1e-6
                                     for p, q in zip(x[2:], y[2:])):
                apart = f"window {int(x[0])} iteration {int(x[1])}"
                break
        out[os.path.basename(ref)] = {"apart": apart or "never"}
    others = [f for f in glob.glob(os.path.join(reference, "**", "*"), recursive=True)
              if os.path.isfile(f) and "/build/" not in f and "precice-profiling" not in f
              and not re.search(r"(-iterations|-convergence|run-\d+)\.log$", f)
              and ("watchpoint" in f or "/output/" in f)]
    worst, files, missing = 0.0, 0, 0
    for ref in others:
        mine = ref.replace(reference, candidate, 1)
        if not os.path.exists(mine):
            missing += 1
            continue
        a, b = numbers(ref), numbers(mine)
        files += 1
        if len(a) != len(b):
            worst = float("inf")
            continue
        worst = max([worst] + [relative_difference(p, q) for p, q in zip(a, b)])
    out["outputs"] = {"files": files, "missing": missing, "largest-relative-difference": worst}
    return out


def corpus(tutorials, tether_build):
    """Every configuration of the checkout through `tether validate`; returns the refused ones."""
    tether = os.path.join(tether_build, "coupling-lib", "tools", "tether")
    configs = sorted(glob.glob(os.path.join(tutorials, "**", "precice-config.xml"),
                               recursive=True))
    refused = []
    for config in configs:
        result = subprocess.run([tether, "validate", config], capture_output=True, text=True)
        if result.returncode != 0:
            refused.append((config, result.stdout + result.stderr))
    print(f"tether validate: {len(configs) - len(refused)} of {len(configs)} tutorial "
          f"configurations accepted")
    for config, output in refused:
        print(f"  refused {config}:\n{output}")
    return refused


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--precice", help="preCICE install prefix (not needed with --corpus-only)")
    parser.add_argument("--tutorials", required=True, help="precice/tutorials checkout")
    parser.add_argument("--tether-build", required=True, help="Tether's build folder")
    parser.add_argument("--workdir", default="side-by-side")
    parser.add_argument("--pyprecice", help="preCICE's Python bindings (a folder to import from)")
    parser.add_argument("--precice-source", help="preCICE's source tree, for its solverdummies")
    parser.add_argument("--corpus-only", action="store_true",
                        help="only run every tutorial configuration through tether validate")
    parser.add_argument("cases", nargs="*", default=sorted(CASES))
    args = parser.parse_args()
    refused = corpus(args.tutorials, args.tether_build)
    if args.corpus_only:
        return 1 if refused else 0
    if not args.precice:
        parser.error("--precice is needed to run the cases")
    precice_env = dict(os.environ)
    precice_env["LD_LIBRARY_PATH"] = os.path.join(args.precice, "lib") + ":" + \
        precice_env.get("LD_LIBRARY_PATH", "")
    tether_env = dict(os.environ)
    build_dir = os.path.abspath(args.tether_build)
    tether_env["PYTHONPATH"] = os.path.join(build_dir, "python") + ":" + os.path.join(
        build_dir, "python", "precice-compat")
    if args.pyprecice:
        precice_env["PYTHONPATH"] = os.path.abspath(args.pyprecice)
    precice_package = os.path.join(args.precice, "lib", "cmake", "precice")
    backends = {
        "precice": (precice_package, precice_env, "Release"),
        "tether": (os.path.join(build_dir, "adapters", "precice-compat"), tether_env, "Release"),
        "precice-debug": (precice_package, precice_env, "Debug"),
    }
    failed = False
    print("| case | solvers | windows | iterations preCICE / Tether | windows with equal "
          "iterations | first differing window | residuals first apart by > 1e-6 | outputs "
          "(largest relative difference) | run time preCICE / Tether | control: preCICE, "
          "solvers -O0: windows with equal iterations, first differing window |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in args.cases:
        if name in PYTHON_CASES and not args.pyprecice:
            print(f"| {name} | skipped: needs --pyprecice |")
            continue
        if name in SOURCE_CASES and not args.precice_source:
            print(f"| {name} | skipped: needs --precice-source |")
            continue
        sources = args.precice_source if name in SOURCE_CASES else args.tutorials
        folders, times = {}, {}
        for backend, (package, env, build_type) in backends.items():
            folders[backend], times[backend], bad = run_case(name, sources, args.workdir,
                                                             backend, package, env, build_type)
            if bad:
                print(f"{name}: the {backend} run failed; see {folders[backend]}/*/run-*.log",
                      file=sys.stderr)
                failed = True
        summary = compare(folders["precice"], folders["tether"])
        control = compare(folders["precice"], folders["precice-debug"])
        control_log = max((v for k, v in control.items() if k.endswith("-iterations.log")),
                          key=lambda v: v["total"], default={})
        logs = [v for k, v in summary.items() if k.endswith("-iterations.log")]
        measured = [v for k, v in summary.items() if k.endswith("-convergence.log")]
        log = max(logs, key=lambda v: v["total"]) if logs else {}
        residual = ", ".join(m["apart"] for m in measured) or "-"
        solvers = "+".join(SOURCE_CASES.get(name, [folder for folder, _ in CASES[name][1]]))
        print(f"| {name} | {solvers} | {log.get('windows', 0)} | {log.get('total', 0)} / "
              f"{log.get('total-tether', 0)} | {log.get('equal-iterations', 0)} | "
              f"{log.get('first-difference') or 'none'} | {residual} | "
              f"{summary['outputs']['largest-relative-difference']:.1e} "
              f"({summary['outputs']['files']} files, {summary['outputs']['missing']} missing) | "
              f"{times['precice']:.1f} s / {times['tether']:.1f} s | "
              f"{control_log.get('equal-iterations', 0)}, "
              f"{control_log.get('first-difference') or 'none'} |")
    return 1 if failed or refused else 0


if __name__ == "__main__":
    sys.exit(main())

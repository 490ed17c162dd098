#!/usr/bin/python3
"""One coupled response of the Isogai case-A typical section in Euler flow (thesis ch. 4).

Writes the flow input, the section input, the coupling configuration and a `tether run` case
into a folder, runs it, and leaves the section's history (section.csv: t, h, alpha, ...) there.

    isogai_case.py --mach 0.825 --vstar 0.68 --out runs/M0.825-V0.680 [options]

Dimensions (docs/reference/isogai-case-a.md, "what varies when V* varies"): the
structure is fixed (b = 0.5 m, omega_h = omega_alpha = 100 rad/s, mu = 60, rho = 1 kg/m^3), the
flow's Mach number is fixed, and the free-stream speed follows the speed index,
U = V* b omega_alpha sqrt(mu); the free-stream pressure then follows from c = U / M.
"""
import argparse
import math
import os
import subprocess
import sys
import time

from tether_flutter.runs import write_run_summary

HERE = os.path.dirname(os.path.abspath(__file__))
GAMMA = 1.4
SEMICHORD, OMEGA_ALPHA, MASS_RATIO, DENSITY = 0.5, 100.0, 60.0, 1.0
# Case A's non-dimensional section (a, x_alpha in semichords), in the keywords of tools/flutter's
# linear solvers; the tutorial's other scripts take it from here.
SECTION = dict(mass_ratio=MASS_RATIO, a=-2.0, x_alpha=1.8, r_alpha2=3.48, frequency_ratio=1.0)
# The release after the default forced start (three plunge periods of 2 pi / omega_h), with a
# millisecond's margin: the damping is measured from here on.
RELEASE = 3 * 2 * math.pi / OMEGA_ALPHA + 1e-3


def scaled_airfoil(path, thickness, folder):
    """The half-table airfoil at `path` with its ordinates scaled to the thickness ratio `thickness`.

    The thesis (§4.1) used the NASA Ames model of the NACA 64A010, 10.6 % thick with a pointed
    trailing edge; its ordinates are not at hand, so the standard 10 % ordinates scaled up are the
    stand-in that gets the thickness — the parameter transonic flow depends on most — right."""
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    points = [(float(x), float(z)) for x, z in rows]
    factor = thickness / (2 * max(z for _, z in points))
    scaled = os.path.join(folder, "airfoil.dat")
    with open(scaled, "w") as f:
        f.write(f"# {os.path.basename(path)} with z/c scaled by {factor:.6f} to {100 * thickness:g} % thickness "
                "(isogai_case.py --thickness). Columns: x/c  z/c (upper surface; lower = -upper).\n")
        for x, z in points:
            f.write(f"{x:.4f} {z * factor:.6f}\n")
    return scaled


def flow_input(args, pressure):
    mesh = {"coarse": "coarse", "thesis": "thesis"}[args.mesh]
    return f"""# Isogai case A, M {args.mach}, V* {args.vstar} (written by isogai_case.py)
mesh.airfoil = {args.airfoil}
mesh.preset = {mesh}
boundary.airfoil = wall
boundary.farfield = farfield
flow.mach = {args.mach}
reference.length = 1
reference.moment_centre = -0.5 0 0
steady.residual_drop = 1e-8
steady.print_every = 0
scheme.flux = {args.flux}
pitching.newton_drop = {args.newton_drop}
pitching.max_newton = {args.max_newton}
run.mode = coupled
coupling.config = precice-config.xml
coupling.participant = Fluid
coupling.mesh = Fluid-Mesh
coupling.length_scale = {2 * SEMICHORD}
coupling.density = {DENSITY}
coupling.pressure = {pressure!r}
coupling.output_every = 0
deformation.method = {args.deformation}
output.directory = fluid-output
""" + "".join(f"{key} = {value}\n" for key, value in args.flow_options)


def motion_keys(args):
    """The thesis' forced start (§4.3), or with --forced the whole run prescribed for tether-flutter rom."""
    if args.forced == "none":
        return f"""forcing.mode = pitch
forcing.amplitude = {args.forcing_amplitude!r}
forcing.cycles = {args.forced_cycles}
"""
    return f"""forced.signal = {args.forced}
forced.h_amplitude = {args.forced_h_amplitude!r}
forced.alpha_amplitude = {args.forced_alpha_amplitude!r}
forced.width = {args.forced_width!r}
forced.start = {args.forced_start!r}
forced.seed = {args.forced_seed}
"""


def section_input(args, dt, windows):
    start = "forced start as in §4.3" if args.forced == "none" else f"prescribed {args.forced} motion"
    return f"""# Isogai case A structure (thesis §2.2.1), {start} (written by isogai_case.py)
section.semichord = {SEMICHORD}
section.a = {SECTION["a"]!r}
section.x_alpha = {SECTION["x_alpha"]!r}
section.r_alpha2 = {SECTION["r_alpha2"]!r}
section.frequency_ratio = {SECTION["frequency_ratio"]!r}
section.mass_ratio = {MASS_RATIO!r}
section.density = {DENSITY}
section.omega_alpha = {OMEGA_ALPHA}
time.dt = {dt!r}
{motion_keys(args)}output.csv = section.csv
output.print_every = {max(1, windows // 10)}
coupling.config = precice-config.xml
coupling.participant = Structure
coupling.mesh = Structure-Mesh
"""


def acceleration_xml(kind):
    if kind == "none":
        return ""
    # serial-implicit with the structure first: what it receives (the loads) is accelerated
    if kind == "aitken":
        return """    <acceleration:aitken>
      <data name="Force" mesh="Structure-Mesh"/>
      <data name="Moment" mesh="Structure-Mesh"/>
      <initial-relaxation value="0.5"/>
    </acceleration:aitken>
"""
    return """    <acceleration:IQN-ILS>
      <data name="Force" mesh="Structure-Mesh"/>
      <data name="Moment" mesh="Structure-Mesh"/>
      <initial-relaxation value="0.5"/>
      <max-used-iterations value="20"/>
      <time-windows-reused value="4"/>
      <filter type="QR2" limit="1e-3"/>
    </acceleration:IQN-ILS>
"""


def config(args, dt, windows):
    # Serial-implicit, the structure first, a fixed number of sub-iterations per step (the
    # thesis' 2): the convergence measure (1e-14) is never met after the release, so every window
    # takes exactly max-iterations. While the pitch is forced the motion does not depend on the
    # loads, the measure is met at once and a window takes one iteration.
    return f"""<?xml version="1.0"?>
<!-- Isogai case A: Euler flow + typical section, M {args.mach}, V* {args.vstar} (isogai_case.py) -->
<precice-configuration>
  <log><sink filter="%Severity% > warning" enabled="true"/></log>
  <data:vector name="Displacement"/>
  <data:scalar name="Rotation"/>
  <data:vector name="Force"/>
  <data:scalar name="Moment"/>
  <mesh name="Fluid-Mesh" dimensions="2"><use-data name="Displacement"/><use-data name="Force"/></mesh>
  <mesh name="Structure-Mesh" dimensions="2">
    <use-data name="Displacement"/><use-data name="Rotation"/><use-data name="Force"/><use-data name="Moment"/>
  </mesh>
  <participant name="Fluid">
    <provide-mesh name="Fluid-Mesh"/>
    <receive-mesh name="Structure-Mesh" from="Structure"/>
    <write-data name="Force" mesh="Fluid-Mesh"/>
    <read-data name="Displacement" mesh="Fluid-Mesh"/>
    <mapping:node-to-element direction="read" from="Structure-Mesh" to="Fluid-Mesh" constraint="consistent" rotation-data="Rotation"/>
    <mapping:node-to-element direction="write" from="Fluid-Mesh" to="Structure-Mesh" constraint="conservative" moment-data="Moment"/>
  </participant>
  <participant name="Structure">
    <provide-mesh name="Structure-Mesh"/>
    <write-data name="Displacement" mesh="Structure-Mesh"/>
    <write-data name="Rotation" mesh="Structure-Mesh"/>
    <read-data name="Force" mesh="Structure-Mesh"/>
    <read-data name="Moment" mesh="Structure-Mesh"/>
  </participant>
  <m2n:sockets acceptor="Fluid" connector="Structure" exchange-directory="."/>
  <coupling-scheme:serial-implicit>
    <participants first="Structure" second="Fluid"/>
    <max-time-windows value="{windows}"/>
    <time-window-size value="{dt!r}"/>
    <max-iterations value="{args.subiterations}"/>
    <exchange data="Displacement" mesh="Structure-Mesh" from="Structure" to="Fluid"/>
    <exchange data="Rotation" mesh="Structure-Mesh" from="Structure" to="Fluid"/>
    <exchange data="Force" mesh="Structure-Mesh" from="Fluid" to="Structure"/>
    <exchange data="Moment" mesh="Structure-Mesh" from="Fluid" to="Structure"/>
    <relative-convergence-measure data="Rotation" mesh="Structure-Mesh" limit="1e-14"/>
{acceleration_xml(args.acceleration)}  </coupling-scheme:serial-implicit>
</precice-configuration>
"""


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mach", type=float, required=True)
    p.add_argument("--vstar", type=float, required=True, help="speed index V* = U / (b omega_alpha sqrt(mu))")
    p.add_argument("--out", required=True, help="folder of this run (created)")
    p.add_argument("--mesh", choices=["coarse", "thesis"], default="thesis")
    p.add_argument("--steps-per-period", type=int, default=100, help="per uncoupled plunge period (thesis: 100)")
    p.add_argument("--periods", type=float, default=12, help="run length in plunge periods, forced ones included")
    p.add_argument("--forced-cycles", type=int, default=3)
    p.add_argument("--forcing-amplitude", type=float, default=1.0, help="forced pitch amplitude, deg (thesis: 1)")
    p.add_argument("--forced", choices=["none", "pulse", "noise"], default="none",
                   help="prescribe the whole run (forced-motion.csv for tether-flutter rom) instead of the forced start")
    p.add_argument("--forced-h-amplitude", type=float, default=0.0, help="--forced: plunge amplitude, m")
    p.add_argument("--forced-alpha-amplitude", type=float, default=0.0, help="--forced: pitch amplitude, deg")
    p.add_argument("--forced-width", type=float, default=None,
                   help="--forced: the pulse's length or the noise's knot spacing, s (default 4 time steps)")
    p.add_argument("--forced-start", type=float, default=None, help="--forced: motion starts here, s (default 2 steps)")
    p.add_argument("--forced-seed", type=int, default=1)
    p.add_argument("--subiterations", type=int, default=2, help="coupling iterations per step (thesis: 2)")
    p.add_argument("--acceleration", choices=["none", "aitken", "iqn-ils"], default="none")
    p.add_argument("--deformation", default="rigid", help="flow mesh motion: rigid, two-zone-laplace, inverse-distance")
    p.add_argument("--newton-drop", type=float, default=1e-3, help="flow residual drop per step (Newton)")
    p.add_argument("--max-newton", type=int, default=10, help="flow Newton iterations per step at most")
    p.add_argument("--flux", choices=["roe", "jst"], default="roe", help="flow scheme (the thesis: a JST-type one)")
    p.add_argument("--thickness", type=float, default=None,
                   help="scale the NACA 64A010 ordinates to this thickness ratio (the thesis' Ames model: 0.106)")
    p.add_argument("--flow-option", action="append", default=[], metavar="KEY=VALUE",
                   help="one more line of the flow input (participants/flow/README.md), e.g. "
                        "mesh.farfield=80; repeatable; a key this script writes already is an error of "
                        "the flow solver (given twice)")
    p.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"), help="Tether build folder")
    p.add_argument("--timeout", type=float, default=3600)
    args = p.parse_args()
    args.flow_options = []
    for option in args.flow_option:
        key, sep, value = option.partition("=")
        if not sep or not key.strip() or not value.strip():
            p.error(f"--flow-option {option!r}: expected KEY=VALUE, e.g. mesh.farfield=80")
        args.flow_options.append((key.strip(), value.strip()))
    args.airfoil = os.path.join(HERE, "..", "..", "participants", "flow", "data", "airfoils", "naca64a010.dat")

    speed = args.vstar * SEMICHORD * OMEGA_ALPHA * math.sqrt(MASS_RATIO)
    sound = speed / args.mach
    pressure = DENSITY * sound * sound / GAMMA
    dt = 2 * math.pi / (OMEGA_ALPHA * args.steps_per_period)  # omega_h = omega_alpha
    windows = int(round(args.periods * args.steps_per_period))
    if args.forced_width is None:
        args.forced_width = 4 * dt
    if args.forced_start is None:
        args.forced_start = 2 * dt
    os.makedirs(args.out, exist_ok=True)
    if args.thickness is not None:
        args.airfoil = scaled_airfoil(args.airfoil, args.thickness, args.out)
    files = {
        "fluid.in": flow_input(args, pressure),
        "structure.in": section_input(args, dt, windows),
        "precice-config.xml": config(args, dt, windows),
        "run.case": f"""# Isogai case A, M {args.mach}, V* {args.vstar}: build/coupling-lib/tools/tether run run.case
timeout = {args.timeout:g}
participant = Fluid
command = {os.path.abspath(os.path.join(args.build, 'participants', 'flow', 'flow-solver'))} fluid.in
participant = Structure
command = {os.path.abspath(os.path.join(args.build, 'participants', 'structure', 'structure-typical-section'))} structure.in
""",
    }
    for name, text in files.items():
        with open(os.path.join(args.out, name), "w") as f:
            f.write(text)
    tether = os.path.join(args.build, "coupling-lib", "tools", "tether")
    if not os.path.exists(tether):
        sys.exit(f"isogai_case.py: no Tether build in {os.path.abspath(args.build)} "
                 f"({tether} is missing): run scripts/build first or pass --build DIR")
    started = time.time()
    result = subprocess.run([tether, "run", "run.case"], cwd=args.out)
    write_run_summary(args.out, time.time() - started)
    sys.exit(result.returncode)


if __name__ == "__main__":
    main()

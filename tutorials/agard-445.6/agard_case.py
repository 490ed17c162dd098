#!/usr/bin/python3
"""One coupled response of the AGARD 445.6 weakened wing at a Mach number of the experiment's.

Writes the flow input, the structure's input, the coupling configuration and a `tether run` case
into a folder, runs it, and leaves the structure's history there (structure-output/history.csv;
plate: time, the six displacements of the tip mid-chord grid, w_229 and w_240 of the tip leading
and trailing edge, and modal-history.csv: the response in the plate's first --monitor-modes
wind-off modes; --structure modal: time, the modal coordinates, ux uy uz of the tip trailing
edge).

    agard_case.py --mach 0.499 --vstar 0.4459 --out runs/V0.4459 [options]
    agard_case.py --mach 0.960 --vstar 0.3 --out X --fingerprint   # a hash of what the run depends on

Flow conditions (experiment.py): at fixed Mach number and speed (the experiment's test speed at
that Mach number) the speed index follows the density through the mass ratio; the static pressure
follows from the density and the speed of sound, p = rho a^2 / gamma.

Procedure: the steady flow at alpha = 0, then the coupled response to a short "dead force" at the
tip mid-chord (a half-sine of --impulse N peak over --impulse-duration s: a tip deflection of
about 0.6 mm, 8e-4 of the semi-span; a pulse on one step alone rings the plate's highest modes,
which the three-level Newmark scheme does not damp), serial-implicit coupling with
--subiterations per step (3, which converge the coupling; the thesis' 2 do not) and IQN-ILS,
node-to-element mapping with rotations between the flow's wing surface and the plate's
mid-surface, the JST flux (its steady lift on the quick mesh is the closest to the vortex
lattice's; README).
"""
import argparse
import hashlib
import os
import subprocess
import sys
import time

import experiment
from tether_flutter.runs import write_run_summary

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
DATA = os.path.join(ROOT, "tutorials", "agard-445.6", "data")
# Spain et al.'s mahogany (its density gives the flutter model's mass, from the experiment's mass
# ratio) with the shear modulus updated to Yates' FE frequencies (make-agard-plate --material spain
# --fit-parameters G12); agard-plate-12x20.bdf is the published Romanelli set.
PLATE = os.path.join(DATA, "agard-plate-12x20-spain-g12.bdf")
YATES = os.path.join(DATA, "yates-modes.dat")
TIP_MID, TIP_LE, TIP_TE = 234, 229, 240  # GRID ids of the 12 x 20 plate's tip row


def flow_input(args, density, pressure):
    return f"""# AGARD 445.6, M {args.mach}, V* {args.vstar} (written by agard_case.py)
mesh.file = {os.path.abspath(args.mesh_file)}
boundary.wing = wall
boundary.symmetry = symmetry
boundary.farfield = farfield
flow.mach = {args.mach}
scheme.flux = {args.flux}
reference.length = 0.27935
reference.area = 0.3534
reference.moment_centre = 0 0 0
steady.residual_drop = 1e-8
steady.print_every = 0
pitching.newton_drop = {args.newton_drop}
pitching.max_newton = {args.max_newton}
run.mode = coupled
coupling.config = precice-config.xml
coupling.participant = Fluid
coupling.mesh = Fluid-Mesh
coupling.length_scale = 1
coupling.density = {density!r}
coupling.pressure = {pressure!r}
coupling.output_every = 0
deformation.method = {args.deformation}
output.directory = fluid-output
"""


def plate_input(args):
    return f"""# AGARD 445.6 weakened wing, 12 x 20 plate (written by agard_case.py)
model.file = {os.path.abspath(args.plate_file)}
analysis = transient
transient.method = direct
time.step = {args.dt!r}
load.grid = {TIP_MID}
load.force = 0 0 {args.impulse!r}
load.duration = {args.impulse_duration!r}
load.shape = half-sine
monitor.grid = {TIP_MID}
monitor.w_grids = {TIP_LE} {TIP_TE}
monitor.modes = {args.monitor_modes}
coupling.config = precice-config.xml
coupling.participant = Structure
coupling.mesh = Structure-Mesh
output.directory = structure-output
"""


def modes_input(args, title, modes, interface=""):
    """structure-modal's input: the same pulse at the tip mid-chord and the tip trailing edge
    monitored for any mode set (or, with --forced, the prescribed motion); `modes` are the modes.*
    lines, `interface` the coupling lines that differ (what the mode set can write and read)."""
    if args.forced == "none":
        start = f"""load.type = impulse
load.position = 0.99350 0.762 0
load.force = 0 0 {args.impulse!r}
load.duration = {args.impulse_duration!r}
"""
    else:
        start = f"""forced.signal = {args.forced}
forced.modes = {args.forced_modes}
forced.amplitude = {args.forced_amplitude!r}
forced.width = {args.forced_width!r}
forced.start = {args.forced_start if args.forced_start is not None else 5 * args.dt!r}
forced.seed = {args.forced_seed}
"""
    return f"""# AGARD 445.6 weakened wing, {title} (written by agard_case.py)
{modes}time.step = {args.dt!r}
integrator = newmark3
{start}output.monitor = 1.1776 0.762 0
output.directory = structure-output
output.print_every = 0
coupling.config = precice-config.xml
coupling.participant = Structure
coupling.mesh = Structure-Mesh
{interface}"""


def modal_input(args):
    # Yates' first four modes: no rotations, so none written and no moments read
    return modes_input(args, "Yates' modes 1-4",
                       f"modes.file = {os.path.abspath(YATES)}\nmodes.format = yates\nmodes.select = 1-4\n",
                       "coupling.rotation = none\ncoupling.moment = none\n")


def mode_table_input(args):
    # A mode table with rotations and triangles — the plate's own modes (structure-plate analysis =
    # modes) or CalculiX's (calculix-modes, participants/structure/tools/calculix) — couples like the plate
    # (node-to-element with rotations).
    return modes_input(args, "plate modes" if args.structure == "plate-modes" else "CalculiX modes",
                       f"modes.file = {os.path.abspath(args.modes_file)}\nmodes.format = csv\n")


def acceleration_xml(kind, loads):
    if kind == "none":
        return ""
    # serial-implicit, the structure first: the loads it receives are accelerated
    data = "".join(f'      <data name="{name}" mesh="Structure-Mesh"/>\n' for name in loads)
    return f"""    <acceleration:IQN-ILS>
{data}      <initial-relaxation value="0.5"/>
      <max-used-iterations value="30"/>
      <time-windows-reused value="5"/>
      <filter type="QR2" limit="1e-3"/>
    </acceleration:IQN-ILS>
"""


def config(args, windows):
    """The plate: node-to-element with rotations and moments. Yates' modes (no rotations, no
    connectivity): the infinite-plate spline in the z = 0 plane carries the displacements to the
    flow surface and, transposed, the forces back, so the virtual work is the same on both sides."""
    plate = args.structure != "modal"  # the plate and mode tables carry rotations and connectivity
    motion, loads = (["Displacement", "Rotation"], ["Force", "Moment"]) if plate else (["Displacement"], ["Force"])
    if plate:
        mappings = """    <mapping:node-to-element direction="read" from="Structure-Mesh" to="Fluid-Mesh" constraint="consistent" rotation-data="Rotation"/>
    <mapping:node-to-element direction="write" from="Fluid-Mesh" to="Structure-Mesh" constraint="conservative" moment-data="Moment"/>"""
    else:
        mappings = """    <mapping:infinite-plate-spline direction="read" from="Structure-Mesh" to="Fluid-Mesh" constraint="consistent" normal="0;0;1"/>
    <mapping:infinite-plate-spline direction="write" from="Fluid-Mesh" to="Structure-Mesh" constraint="conservative" normal="0;0;1"/>"""
    data = "".join(f'  <data:vector name="{name}"/>\n' for name in motion + loads)
    use = "".join(f'<use-data name="{name}"/>' for name in motion + loads)
    writes = "".join(f'    <write-data name="{name}" mesh="Structure-Mesh"/>\n' for name in motion)
    reads = "".join(f'    <read-data name="{name}" mesh="Structure-Mesh"/>\n' for name in loads)
    exchanges = "".join(f'    <exchange data="{name}" mesh="Structure-Mesh" from="Structure" to="Fluid"/>\n'
                        for name in motion)
    exchanges += "".join(f'    <exchange data="{name}" mesh="Structure-Mesh" from="Fluid" to="Structure"/>\n'
                         for name in loads)
    return f"""<?xml version="1.0"?>
<!-- AGARD 445.6: Euler flow + {args.structure}, M {args.mach}, V* {args.vstar} (agard_case.py) -->
<precice-configuration>
  <log><sink filter="%Severity% > warning" enabled="true"/></log>
{data}  <mesh name="Fluid-Mesh" dimensions="3"><use-data name="Displacement"/><use-data name="Force"/></mesh>
  <mesh name="Structure-Mesh" dimensions="3">{use}</mesh>
  <participant name="Fluid">
    <provide-mesh name="Fluid-Mesh"/>
    <receive-mesh name="Structure-Mesh" from="Structure"/>
    <write-data name="Force" mesh="Fluid-Mesh"/>
    <read-data name="Displacement" mesh="Fluid-Mesh"/>
{mappings}
  </participant>
  <participant name="Structure">
    <provide-mesh name="Structure-Mesh"/>
{writes}{reads}  </participant>
  <m2n:sockets acceptor="Fluid" connector="Structure" exchange-directory="."/>
{scheme(args, windows, exchanges, loads)}</precice-configuration>
"""


def scheme(args, windows, exchanges, loads):
    """Serial-implicit with the structure first; a prescribed motion needs no iterations:
    serial-explicit, the structure first, so each load it reads answers the motion it wrote."""
    if args.forced != "none":
        return f"""  <coupling-scheme:serial-explicit>
    <participants first="Structure" second="Fluid"/>
    <max-time-windows value="{windows}"/>
    <time-window-size value="{args.dt!r}"/>
{exchanges}  </coupling-scheme:serial-explicit>
"""
    return f"""  <coupling-scheme:serial-implicit>
    <participants first="Structure" second="Fluid"/>
    <max-time-windows value="{windows}"/>
    <time-window-size value="{args.dt!r}"/>
    <max-iterations value="{args.subiterations}"/>
{exchanges}    <relative-convergence-measure data="Displacement" mesh="Structure-Mesh" limit="1e-14"/>
{acceleration_xml(args.acceleration, loads)}  </coupling-scheme:serial-implicit>
"""


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mach", type=float, default=0.499,
                   help="free-stream Mach number: one of the experiment's (experiment.py), or any with --speed")
    p.add_argument("--speed", type=float, help="free-stream speed, m/s (default: the experiment's at --mach)")
    p.add_argument("--vstar", type=float, required=True, help="speed index (V* = U / (b_s omega_alpha sqrt(mu)))")
    p.add_argument("--out", help="folder of this run (created)")
    p.add_argument("--fingerprint", action="store_true",
                   help="print a hash of the inputs this run would write and the programs it would run; run nothing")
    p.add_argument("--monitor-modes", type=int, default=4,
                   help="plate: the response in this many wind-off modes (structure-output/modal-history.csv)")
    p.add_argument("--mesh", choices=["quick", "fine"], default="quick")
    p.add_argument("--structure", choices=["plate", "modal", "calculix", "plate-modes"], default="plate",
                   help="the 12 x 20 FE plate (node-to-element with rotations), Yates' modes 1-4 (plate "
                        "spline), CalculiX's modes of the plate or the plate's own modes (--modes-file; "
                        "node-to-element)")
    p.add_argument("--modes-file", help="--structure calculix / plate-modes: the mode table calculix-modes or "
                                        "structure-plate (analysis = modes) wrote; agard_flutter.py makes both")
    p.add_argument("--forced", choices=["none", "pulse", "noise"], default="none",
                   help="prescribed modal motion instead of the free response (a mode-set structure): the "
                        "generalized aerodynamic forces in structure-output/forced-motion.csv")
    p.add_argument("--forced-modes", default="1-4", help="--forced: the mode numbers that move (pulse: one)")
    p.add_argument("--forced-amplitude", type=float, default=0.0, help="--forced: modal coordinate amplitude")
    p.add_argument("--forced-width", type=float, default=0.01,
                   help="--forced: s, pulse length or noise knot spacing")
    p.add_argument("--forced-start", type=float, help="--forced: s, when the motion starts (default 5 steps)")
    p.add_argument("--forced-seed", type=int, default=1, help="--forced noise: the sequences' seed")
    p.add_argument("--plate-file", default=PLATE,
                   help="the plate's bulk data (default: Spain et al.'s materials, G12 updated to Yates' "
                        "frequencies; make-agard-plate writes others)")
    p.add_argument("--mesh-file", help="a flow mesh (default: mesh/agard-<mesh>.msh, made by make_mesh.py)")
    p.add_argument("--dt", type=float, default=0.002, help="time step, s (thesis: 0.002)")
    p.add_argument("--duration", type=float, default=0.14, help="physical time of the response, s")
    p.add_argument("--subiterations", type=int, default=3,
                   help="coupling iterations per step (3: converged to the damping fit's noise — README, Sub-iterations; the thesis used 2)")
    p.add_argument("--acceleration", choices=["none", "iqn-ils"], default="iqn-ils")
    p.add_argument("--impulse", type=float, default=1.5,
                   help="peak N of the half-sine dead force at the tip mid-chord (1.5: tip ~0.6 mm)")
    p.add_argument("--impulse-duration", type=float, default=0.01, help="s, length of the half-sine")
    p.add_argument("--deformation", default="two-zone-laplace", help="two-zone-laplace, inverse-distance")
    p.add_argument("--newton-drop", type=float, default=1e-3)
    p.add_argument("--max-newton", type=int, default=10, help="flow Newton iterations per step at most")
    p.add_argument("--flux", choices=["roe", "jst"], default="jst",
                   help="flow scheme: roe (van Albada limited) or jst (the thesis' scheme type)")
    p.add_argument("--flow-ranks", type=int, default=1, help="MPI ranks of the flow solver")
    p.add_argument("--build", default=os.path.join(ROOT, "build"), help="Tether build folder")
    p.add_argument("--timeout", type=float, default=3600)
    args = p.parse_args()
    if not args.mesh_file:
        args.mesh_file = os.path.join(HERE, "mesh", f"agard-{args.mesh}.msh")
        if not os.path.exists(args.mesh_file):
            subprocess.run([sys.executable, os.path.join(HERE, "make_mesh.py"), "--size", args.mesh], check=True)

    if args.structure in ("calculix", "plate-modes") and not (args.modes_file and os.path.exists(args.modes_file)):
        p.error(f"--structure {args.structure} needs --modes-file MODES.csv from calculix-modes or structure-plate "
                "(agard_flutter.py writes both)")
    if args.forced != "none" and args.structure == "plate":
        p.error("--forced moves modes: use a mode-set structure (--structure plate-modes --modes-file ...)")
    if args.forced != "none" and not args.forced_amplitude > 0:
        p.error("--forced needs --forced-amplitude > 0 (a modal coordinate)")

    try:
        flow = experiment.conditions(args.mach, args.vstar, args.speed)
    except ValueError as error:
        p.error(str(error))
    files = inputs(args, flow)
    if args.fingerprint:
        print(fingerprint(args, files))
        return
    if not args.out:
        p.error("--out FOLDER is needed (except with --fingerprint)")
    os.makedirs(args.out, exist_ok=True)
    for name, text in files.items():
        with open(os.path.join(args.out, name), "w") as f:
            f.write(text)
    env = dict(os.environ)
    if args.flow_ranks > 1:  # mpirun as root (containers) and loopback only
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                   OMPI_MCA_oob_tcp_if_include="lo", OMPI_MCA_btl_tcp_if_include="lo")
    started = time.time()
    result = subprocess.run([os.path.join(os.path.abspath(args.build), "coupling-lib", "tools", "tether"), "run",
                             "run.case"], cwd=args.out, env=env)
    write_run_summary(args.out, time.time() - started)
    sys.exit(result.returncode)


def programs(args):
    build = os.path.abspath(args.build)
    structure = "plate" if args.structure == "plate" else "modal"
    return {"flow": os.path.join(build, "participants", "flow", "flow-solver"),
            "structure": os.path.join(build, "participants", "structure", "structure-" + structure),
            "tether": os.path.join(build, "coupling-lib", "tools", "tether")}


def inputs(args, flow):
    """The run's files: flow and structure inputs, coupling configuration, `tether run` case."""
    windows = int(round(args.duration / args.dt))
    run = programs(args)
    note = " (speed of sound assumed 335 m/s)" if args.speed is None and experiment.speed(args.mach)[1] else ""
    return {
        "fluid.in": flow_input(args, flow["density"], flow["pressure"]),
        "structure.in": {"plate": plate_input, "modal": modal_input, "calculix": mode_table_input,
                         "plate-modes": mode_table_input}[args.structure](args),
        "precice-config.xml": config(args, windows),
        "run.case": f"""# AGARD 445.6, M {args.mach}, V* {args.vstar}: rho {flow['density']:.5g} kg/m^3, p {flow['pressure']:.6g} Pa, U {flow['velocity']:.5g} m/s{note}
# build/coupling-lib/tools/tether run run.case
timeout = {args.timeout:g}
participant = Fluid
command = {run['flow']} fluid.in
{f"ranks = {args.flow_ranks}" if args.flow_ranks > 1 else ""}
participant = Structure
command = {run['structure']} structure.in
""",
    }


def fingerprint(args, files):
    """A hash of everything the run depends on: its input texts, the files they name (mesh,
    plate or mode table) and the programs with the coupling library they load."""
    digest = hashlib.sha256()
    for name in sorted(files):
        digest.update(name.encode() + b"\0" + files[name].encode() + b"\0")
    named = [args.mesh_file, args.plate_file if args.structure == "plate" else
             (YATES if args.structure == "modal" else args.modes_file)]
    library_dir = os.path.join(os.path.abspath(args.build), "coupling-lib")
    libraries = sorted(os.path.join(library_dir, f) for f in os.listdir(library_dir) if f.startswith("libtether.so"))
    for path in named + list(programs(args).values()) + libraries:
        with open(path, "rb") as f:
            digest.update(hashlib.sha256(f.read()).digest())
    return digest.hexdigest()


if __name__ == "__main__":
    main()

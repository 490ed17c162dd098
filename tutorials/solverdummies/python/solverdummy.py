#!/usr/bin/env python3
"""solverdummy.py CONFIG PARTICIPANT [VERTICES] — the solverdummy protocol in Python through
Tether's Python module (adapters/python; PYTHONPATH=build/python). It couples with the C++, C
and Fortran solverdummies over the same configuration: each side writes what it read plus one."""
import sys

import numpy as np

import tether


def main(argv):
    if len(argv) not in (3, 4):
        print("usage: solverdummy.py CONFIG SolverOne|SolverTwo [VERTICES]", file=sys.stderr)
        return 2
    config, name = argv[1], argv[2]
    vertices = int(argv[3]) if len(argv) == 4 else 3
    if vertices < 1:
        print(f"solverdummy.py: VERTICES must be a positive number, not '{argv[3]}'", file=sys.stderr)
        return 2
    one = name == "SolverOne"
    mesh = "SolverOne-Mesh" if one else "SolverTwo-Mesh"
    write_name, read_name = ("Data-One", "Data-Two") if one else ("Data-Two", "Data-One")

    participant = tether.Participant(name, config, 0, 1)
    dimensions = participant.get_mesh_dimensions(mesh)
    positions = np.repeat(np.arange(vertices, dtype=float)[:, None], dimensions, axis=1)
    ids = participant.set_mesh_vertices(mesh, positions)
    data_dimensions = participant.get_data_dimensions(mesh, write_name)
    write_values = np.repeat(np.arange(vertices, dtype=float)[:, None], data_dimensions, axis=1)
    read_values = np.zeros_like(write_values)

    if participant.requires_initial_data():
        participant.write_data(mesh, write_name, ids, write_values)
    participant.initialize()

    windows = calls = repeats = 0
    while participant.is_coupling_ongoing():
        if participant.requires_writing_checkpoint():
            print(f"{name}: writing iteration checkpoint")
        dt = participant.get_max_time_step_size()
        read_values = participant.read_data(mesh, read_name, ids, dt)
        write_values = read_values + 1.0
        participant.write_data(mesh, write_name, ids, write_values)
        participant.advance(dt)
        calls += 1
        if participant.requires_reading_checkpoint():
            repeats += 1
            print(f"{name}: reading iteration checkpoint")
        elif participant.is_time_window_complete():
            windows += 1
            print(f"{name}: advancing in time")
    participant.finalize()
    values = " ".join(f"{v:g}" for v in np.ravel(read_values))
    print(f"{name}: {windows} time windows, {calls} solver calls, {repeats} repeated iterations; "
          f"last values read: {values}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except (RuntimeError, ValueError) as error:  # Tether's errors: the message says it all
        print(f"solverdummy.py: {error}", file=sys.stderr)
        sys.exit(1)

#!/usr/bin/env python3
"""The Python module's own checks (ctest adapters.python_module; PYTHONPATH = the build tree's
python/): import and version, numpy shapes in and out, and errors as Python exceptions with the
library's message. Coupling across languages is tested by ctest LanguageBindings.*."""
import os
import sys
import tempfile
import unittest

import numpy as np

import tether

HERE = os.path.dirname(os.path.abspath(__file__))
CONFIG = os.path.join(HERE, "..", "..", "..", "tutorials", "solverdummies", "precice-config.xml")


class TetherModule(unittest.TestCase):
    def test_version(self):
        self.assertRegex(tether.__version__, r"^\d+\.\d+\.\d+$")
        self.assertIn(tether.__version__, tether.get_version_information())

    def test_missing_configuration_is_a_runtime_error_naming_the_file(self):
        with tempfile.TemporaryDirectory() as d:
            missing = os.path.join(d, "missing.xml")
            with self.assertRaisesRegex(RuntimeError, "missing.xml: cannot open the configuration file"):
                tether.Participant("SolverOne", missing, 0, 1)

    def test_unknown_participant_is_a_runtime_error(self):
        with self.assertRaisesRegex(RuntimeError, "SolverThree"):
            tether.Participant("SolverThree", CONFIG, 0, 1)

    def test_vertices_in_ids_out(self):
        p = tether.Participant("SolverOne", CONFIG, 0, 1)
        self.assertEqual(p.get_mesh_dimensions("SolverOne-Mesh"), 3)
        self.assertEqual(p.get_data_dimensions("SolverOne-Mesh", "Data-One"), 3)
        ids = p.set_mesh_vertices("SolverOne-Mesh", np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]]))
        self.assertEqual(ids.dtype, np.int32)
        self.assertEqual(list(ids), [0, 1, 2])
        self.assertEqual(p.set_mesh_vertex("SolverOne-Mesh", [3.0, 0, 0]), 3)
        self.assertEqual(p.get_mesh_vertex_size("SolverOne-Mesh"), 4)
        # A flat array of whole rows is accepted as well (the C layout).
        more = p.set_mesh_vertices("SolverOne-Mesh", np.arange(6, dtype=float))
        self.assertEqual(list(more), [4, 5])

    def test_wrong_shapes_are_value_errors(self):
        p = tether.Participant("SolverOne", CONFIG, 0, 1)
        with self.assertRaisesRegex(ValueError, "not a whole number of rows of 3"):
            p.set_mesh_vertices("SolverOne-Mesh", np.zeros(4))
        with self.assertRaisesRegex(ValueError, "set_mesh_vertex position: 2 values for a 3-dimensional"):
            p.set_mesh_vertex("SolverOne-Mesh", [1.0, 2.0])
        with self.assertRaisesRegex(ValueError, "set_mesh_vertex position: 6 values"):
            p.set_mesh_vertex("SolverOne-Mesh", [1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
        ids = p.set_mesh_vertices("SolverOne-Mesh", np.zeros((2, 3)))
        with self.assertRaisesRegex(ValueError, "2 vertex ids but 1 rows"):
            p.write_data("SolverOne-Mesh", "Data-One", ids, np.zeros(3))

    def test_unknown_mesh_is_a_runtime_error_with_the_name(self):
        p = tether.Participant("SolverOne", CONFIG, 0, 1)
        with self.assertRaisesRegex(RuntimeError, "NoSuchMesh"):
            p.get_mesh_dimensions("NoSuchMesh")


if __name__ == "__main__":
    unittest.main(verbosity=2)

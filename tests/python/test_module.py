"""The Python module on the bundled data: what it reads, what the retargeter gives, its errors."""
import os
import sys
import tempfile
import unittest

import numpy as np

import retarget2d

DATA = os.path.join(os.environ["RETARGET2D_SOURCE_DIR"], "data")
GALLOP = os.path.join(DATA, "motions", "horse-gallop")
CAMEL = os.path.join(DATA, "characters", "camel", "image.png")


class Module(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.gallop = retarget2d.read_sequence(GALLOP)
        cls.camel = retarget2d.read_target(CAMEL)
        cls.rt = retarget2d.Retargeter(cls.gallop, cls.camel)

    def test_reads_the_sequence_and_the_target(self):
        s = self.gallop
        self.assertEqual(len(s), 24)
        self.assertEqual(s.vertices.shape[1], 2)
        self.assertEqual(s.faces.shape[1], 3)
        self.assertEqual(len(s.frames), 24)
        self.assertEqual(s.frames[0].shape, s.vertices.shape)
        self.assertLess(s.faces.max(), len(s.vertices))
        t = self.camel
        self.assertEqual(t.size, (1000, 886))
        self.assertGreater(len(t.faces), 1000)  # about 2000 asked for
        labels = {n.label for n in t.skeleton.nodes}
        self.assertEqual(labels, {"A", "C", "E"})
        self.assertIn('"retarget2d.skeleton/1"', t.skeleton.to_json())

    def test_frames_move_the_target_and_keep_it_whole(self):
        rt = self.rt
        self.assertEqual(len(rt), 24)
        self.assertGreaterEqual(len(rt.pairs), 3)
        a, b = rt.frame(0), rt.frame(12)
        self.assertEqual(a.vertices.shape, self.camel.vertices.shape)
        self.assertEqual(a.flipped, 0)
        self.assertGreater(np.linalg.norm(a.vertices - b.vertices, axis=1).max(), 10)
        # The same frame twice is the same solve.
        self.assertTrue(np.array_equal(rt.frame(12).vertices, b.vertices))
        self.assertEqual(a.nodes.shape, (len(rt.target_skeleton.nodes), 2))

    def test_beta_and_weights_change_the_solve(self):
        rt = self.rt
        one = rt.frame(5).vertices
        rt.set_beta(2)
        self.assertGreater(np.abs(rt.frame(5).vertices - one).max(), 1)
        rt.set_beta("one")
        self.assertLess(np.abs(rt.frame(5).vertices - one).max(), 1e-6)
        # The paper's matcher picks its pairs by the weights (the default one by the body plan).
        rt.set_matcher("paper")
        paper = rt.frame(5).vertices
        rt.set_weights(1.0, 0.0)
        self.assertGreaterEqual(len(rt.pairs), 3)
        self.assertGreater(np.abs(rt.frame(5).vertices - paper).max(), 1)
        rt.set_matcher("default")
        rt.set_weights(0.5, 0.5)
        self.assertLess(np.abs(rt.frame(5).vertices - one).max(), 1e-6)

    def test_joints(self):
        j = retarget2d.motion_joints(self.gallop)
        self.assertEqual(j.parts.shape, (len(self.gallop.faces),))
        joints = [b for b in j.borders if b.joint]
        self.assertGreaterEqual(len(joints), 8)  # knees, hocks, fetlocks, shoulders, hips at least
        self.assertEqual(len(j.tracks), 24)
        self.assertEqual(j.tracks[0].shape, (len(j.skeleton.nodes), 2))
        for joint in joints:
            self.assertGreaterEqual(joint.turn, 10)

    def test_writes_a_run(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "camel")
            report = self.rt.write(out, formats="obj,png")
            self.assertEqual(report["frames"], 24)
            self.assertEqual(report["flipped"], 0)
            self.assertTrue(os.path.exists(os.path.join(out, "report.json")))
            self.assertTrue(os.path.exists(os.path.join(out, "frames", "frame_0024.png")))

    def test_bad_input_raises_naming_it(self):
        with self.assertRaisesRegex(retarget2d.InputError, "/nonexistent"):
            retarget2d.read_sequence("/nonexistent")
        with self.assertRaisesRegex(retarget2d.InputError, "camel.png"):
            retarget2d.read_target("/nonexistent/camel.png")
        with self.assertRaises(IndexError):
            self.rt.frame(24)
        with self.assertRaisesRegex(ValueError, "beta"):
            self.rt.set_beta("wide")
        with self.assertRaisesRegex(ValueError, "formats"):
            with tempfile.TemporaryDirectory() as tmp:
                self.rt.write(os.path.join(tmp, "never"), formats="avi")
        with self.assertRaisesRegex(ValueError, "matcher"):
            self.rt.set_matcher("nearest")
        with self.assertRaisesRegex(ValueError, "transfer"):
            retarget2d.Retargeter(self.gallop, self.camel, transfer="walk")


if __name__ == "__main__":
    unittest.main(verbosity=2)

"""Every example script in scripts/examples runs on the bundled data and does what its docstring says."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.environ["RETARGET2D_SOURCE_DIR"]
EXAMPLES = os.path.join(ROOT, "scripts", "examples")
GALLOP = os.path.join(ROOT, "data", "motions", "horse-gallop")
CAMEL = os.path.join(ROOT, "data", "characters", "camel", "image.png")
GOAT = os.path.join(ROOT, "data", "characters", "goat", "image.png")


def run(script, *args):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args], capture_output=True, text=True,
                          timeout=600)


class Examples(unittest.TestCase):
    def test_every_example_is_tested(self):
        self.assertEqual(sorted(f for f in os.listdir(EXAMPLES) if f.endswith(".py")),
                         ["batch_export.py", "sweep_weights.py"])

    def test_batch_export(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            r = run("batch_export.py", GALLOP, out, CAMEL, GOAT)
            self.assertEqual(r.returncode, 0, r.stderr)
            for name in ("camel", "goat"):
                with open(os.path.join(out, name, "report.json")) as f:
                    self.assertEqual(json.load(f)["frames"], 24)
                self.assertTrue(os.path.exists(os.path.join(out, name, "animation.mp4")))
            self.assertEqual(len(r.stdout.splitlines()), 2)
            bad = run("batch_export.py", "/nonexistent/gallop", out, CAMEL)
            self.assertEqual(bad.returncode, 2)
            self.assertIn("/nonexistent/gallop", bad.stderr)
            self.assertEqual(len(bad.stderr.splitlines()), 1)

    def test_sweep_weights(self):
        r = run("sweep_weights.py", GALLOP, CAMEL, "3")
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = [line.split() for line in r.stdout.splitlines()[1:]]
        self.assertEqual([float(row[0]) for row in rows], [0.0, 0.5, 1.0])
        self.assertTrue(all(int(row[2]) >= 3 for row in rows))
        self.assertEqual(float(rows[1][4]), 0.0)  # the middle setting against itself
        self.assertGreater(max(float(row[4]) for row in rows), 1.0)  # the weights move the paper's match
        bad = run("sweep_weights.py", GALLOP, CAMEL, "three")
        self.assertEqual(bad.returncode, 2)
        self.assertIn("STEPS three", bad.stderr)
        self.assertEqual(len(bad.stderr.splitlines()), 1)


if __name__ == "__main__":
    unittest.main(verbosity=2)

"""`keyswarm wedge` (issue 27): variations rendered, scored with the engine's diagnostics and ranked;
a deliberately implausible one ranks last, the same for any run and thread count."""

import json
import os
import pathlib
import subprocess
import tempfile
import unittest

import keyswarm

SOURCE = pathlib.Path(os.environ["KEYSWARM_SOURCE_DIR"])
EXE = os.environ["KEYSWARM_EXE"]
HOWDY = SOURCE / "resources" / "examples" / "howdy.keyswarm"


def small_howdy(folder):
    """howdy with 1500 particles, strong turbulence and plausibility tested on its forming keyframe."""
    doc = keyswarm.open(str(HOWDY))
    doc.sources[0].count = 1500
    doc.forces["turbulence"].strength = 3
    form = doc.keyframes["6"]
    form.plausibility.enabled = True
    path = pathlib.Path(folder) / "small-howdy.keyswarm"
    doc.save(str(path))
    return path


def wedge(scene, out, *options):
    return subprocess.run([EXE, "wedge", str(scene), "-o", str(out), *options], capture_output=True, text=True)


class WedgeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.scene = small_howdy(cls.tmp.name)
        cls.runs = {}
        for threads in ("1", "2"):
            out = pathlib.Path(cls.tmp.name) / f"wedge-{threads}"
            # Arrival 3 frames after activation (55) under strong turbulence: implausible.
            result = wedge(cls.scene, out, "--vary", "keyframes[6].arrival=100,58,115,130",
                           "--vary", "settings.look.exposure=1,1.5", "--frames", "0-131",
                           "--size", "64x36", "--threads", threads)
            assert result.returncode == 0, result.stderr
            cls.runs[threads] = (out, json.loads((out / "wedge.json").read_text()))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_implausible_variation_ranks_last(self):
        out, report = self.runs["1"]
        variations = report["variations"]
        self.assertEqual(len(variations), 8)
        self.assertEqual([v["rank"] for v in variations], list(range(1, 9)))
        scores = [v["score"] for v in variations]
        self.assertEqual(scores, sorted(scores, reverse=True))
        # Exposure changes the look, not the motion: the two arrivals at 58 tie, last.
        self.assertEqual([v["values"]["keyframes[6].arrival"] for v in variations[-2:]], [58, 58])
        # ... and far below every plausible one
        self.assertLess(5 * variations[-2]["score"], min(v["score"] for v in variations[:-2]))
        for v in variations:
            self.assertTrue((out / v["thumbnail"]).is_file(), v["thumbnail"])
        sheet = (out / "contact_sheet.png").read_bytes()
        self.assertTrue(sheet.startswith(b"\x89PNG"))

    def test_ranking_is_the_same_for_any_thread_count_and_run(self):
        one = [(v["index"], v["score"]) for v in self.runs["1"][1]["variations"]]
        two = [(v["index"], v["score"]) for v in self.runs["2"][1]["variations"]]
        self.assertEqual(one, two)
        out = pathlib.Path(self.tmp.name) / "again"
        result = wedge(self.scene, out, "--vary", "keyframes[6].arrival=100,58,115,130",
                       "--vary", "settings.look.exposure=1,1.5", "--frames", "0-131", "--size", "64x36")
        self.assertEqual(result.returncode, 0, result.stderr)
        again = [(v["index"], v["score"]) for v in json.loads((out / "wedge.json").read_text())["variations"]]
        self.assertEqual(one, again)

    def test_bad_paths_and_ranges_exit_2_with_one_line(self):
        out = pathlib.Path(self.tmp.name) / "bad"
        for vary, expected in [("forces[hurricane].strength=1:2:3", "forces[hurricane]"),
                               ("forces[turbulence].strenght=1:2:3", "unknown field"),
                               ("forces[turbulence].strength=1:2:0", "count"),
                               ("forces[turbulence].strength=0.5:2", "A:B:N"),
                               ("forces[turbulence].frequency=-5,1", "forces[0].frequency"),
                               ("nonsense", "PATH=")]:
            result = wedge(self.scene, out, "--vary", vary, "--size", "64x36")
            self.assertEqual(result.returncode, 2, vary)
            lines = result.stderr.strip().splitlines()
            self.assertEqual(len(lines), 1, result.stderr)
            self.assertIn(expected, lines[0])
        result = wedge(self.scene, out, "--vary", "seed=1:2", "--frames", "0-9999")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--frames", result.stderr)
        result = wedge(HOWDY, out, "--vary", "seed=1:2")  # no keyframe tests plausibility
        self.assertEqual(result.returncode, 2)
        self.assertIn("--rank plausibility", result.stderr)
        result = wedge(self.scene.parent / "missing.keyswarm", out, "--vary", "seed=1:2")
        self.assertEqual(result.returncode, 2)
        self.assertFalse(out.exists())


if __name__ == "__main__":
    unittest.main()

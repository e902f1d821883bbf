"""`keyswarm farm slurm --wedge` (issue 27): the variations of a wedge as a Slurm job array, one task
per variation, and a gather job that ranks them. There is no cluster here, so the scripts are parsed
and then run as Slurm would run them: every array task by bash with its SLURM_ARRAY_TASK_ID (in a
shuffled order), then the gather script. The ranking, the scores, wedge.json and the contact sheet
must be exactly those of a local `keyswarm wedge`."""

import json
import os
import pathlib
import shlex
import subprocess
import tempfile
import unittest

import keyswarm

SOURCE = pathlib.Path(os.environ["KEYSWARM_SOURCE_DIR"])
EXE = os.environ["KEYSWARM_EXE"]
HOWDY = SOURCE / "resources" / "examples" / "howdy.keyswarm"
VARY = ["--vary", "keyframes[6].arrival=100,58,120", "--vary", "settings.look.exposure=1,1.5"]
OPTIONS = ["--frames", "0-121", "--size", "48x27"]


def small_howdy(folder):
    doc = keyswarm.open(str(HOWDY))
    doc.sources[0].count = 600
    doc.forces["turbulence"].strength = 3
    doc.keyframes["6"].plausibility.enabled = True
    path = pathlib.Path(folder) / "small howdy.keyswarm"  # a space: quoted in the scripts
    doc.save(str(path))
    return path


def run(*args, env=None):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, env=env)


def sbatch_options(script):
    """The #SBATCH options of a script, as a dict."""
    options = {}
    for line in script.splitlines():
        if line.startswith("#SBATCH "):
            key, _, value = line[len("#SBATCH "):].partition("=")
            options[key] = value
    return options


class FarmWedgeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.root = pathlib.Path(cls.tmp.name)
        cls.scene = small_howdy(cls.tmp.name)
        cls.local = cls.root / "local"
        result = run(EXE, "wedge", cls.scene, "-o", cls.local, *VARY, *OPTIONS)
        assert result.returncode == 0, result.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_dry_run_prints_an_array_of_one_task_per_variation_and_a_gather(self):
        farm = self.root / "dry"
        result = run(EXE, "farm", "slurm", self.scene, "-o", farm, "--wedge", *VARY, *OPTIONS,
                     "--threads", "2", "--partition", "short", "--dry-run")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertFalse(farm.exists())  # a dry run writes nothing
        parts = result.stdout.split("==> ")[1:]
        self.assertEqual([p.split(" <==")[0] for p in parts],
                         [str(farm / "slurm" / "wedge.sh"), str(farm / "slurm" / "gather.sh")])
        wedge, gather = (p.split(" <==\n", 1)[1] for p in parts)
        options = sbatch_options(wedge)
        self.assertEqual(options["--array"], "0-5")
        self.assertEqual(options["--cpus-per-task"], "2")
        self.assertEqual(options["--partition"], "short")
        self.assertEqual(options["--chdir"], str(farm))
        self.assertIn("set -euo pipefail", wedge.splitlines())
        command = shlex.split(wedge.strip().splitlines()[-1])
        self.assertEqual(command[:5], ["exec", EXE, "wedge", str(self.scene), "-o"])
        self.assertEqual(command[5], str(farm))
        self.assertEqual(command[6:], VARY + OPTIONS + ["--rank", "plausibility", "--threads", "2",
                                                        "--task", "$SLURM_ARRAY_TASK_ID"])
        options = sbatch_options(gather)
        self.assertEqual(options["--cpus-per-task"], "1")
        self.assertEqual(options["--kill-on-invalid-dep"], "yes")
        self.assertNotIn("--array", options)
        self.assertEqual(shlex.split(gather.strip().splitlines()[-1]), ["exec", EXE, "wedge", "--gather", str(farm)])

    def test_the_array_tasks_and_the_gather_give_the_local_wedge(self):
        farm = self.root / "farm"
        result = run(EXE, "farm", "slurm", self.scene, "-o", farm, "--wedge", *VARY, *OPTIONS)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("6 array tasks", result.stdout)
        scripts = farm / "slurm"
        self.assertTrue(os.access(scripts / "wedge.sh", os.X_OK))
        # Slurm runs the tasks in any order, on any node.
        for task in (4, 1, 5, 0, 3, 2):
            env = dict(os.environ, SLURM_ARRAY_TASK_ID=str(task))
            result = run("bash", scripts / "wedge.sh", env=env)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertTrue((farm / f"v{task:03d}" / "score.json").is_file())
        self.assertFalse((farm / "wedge.json").exists())  # the tasks rank nothing
        result = run("bash", scripts / "gather.sh")
        self.assertEqual(result.returncode, 0, result.stderr)

        local = json.loads((self.local / "wedge.json").read_text())
        gathered = json.loads((farm / "wedge.json").read_text())
        self.assertEqual([(v["index"], v["score"]) for v in gathered["variations"]],
                         [(v["index"], v["score"]) for v in local["variations"]])
        self.assertEqual(gathered, local)
        self.assertEqual((farm / "wedge.json").read_bytes(), (self.local / "wedge.json").read_bytes())
        self.assertEqual((farm / "contact_sheet.png").read_bytes(), (self.local / "contact_sheet.png").read_bytes())
        # The implausible arrivals rank last, as locally.
        self.assertEqual([v["values"]["keyframes[6].arrival"] for v in gathered["variations"][-2:]], [58, 58])
        for v in gathered["variations"]:
            self.assertEqual((farm / v["thumbnail"]).read_bytes(), (self.local / v["thumbnail"]).read_bytes())

        # A local wedge's folder gathers to itself.
        before = (self.local / "wedge.json").read_bytes()
        result = run(EXE, "wedge", "--gather", self.local)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual((self.local / "wedge.json").read_bytes(), before)

        # A second wedge into the same folder is refused before anything is written.
        result = run(EXE, "farm", "slurm", self.scene, "-o", farm, "--wedge", *VARY, *OPTIONS)
        self.assertEqual(result.returncode, 2)
        self.assertIn("already exists", result.stderr)

    def test_a_missing_or_foreign_task_fails_the_gather_with_one_line(self):
        farm = self.root / "partial"
        self.assertEqual(run(EXE, "farm", "slurm", self.scene, "-o", farm, "--wedge", *VARY, *OPTIONS).returncode, 0)
        for task in (0, 1, 2, 4, 5):  # task 3 "failed"
            env = dict(os.environ, SLURM_ARRAY_TASK_ID=str(task))
            self.assertEqual(run("bash", farm / "slurm" / "wedge.sh", env=env).returncode, 0)
        result = run(EXE, "wedge", "--gather", farm)
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn("v003/score.json", result.stderr)
        self.assertFalse((farm / "wedge.json").exists())
        # A score file of another wedge (other frames) is refused too.
        other = self.root / "other"
        self.assertEqual(run(EXE, "wedge", self.scene, "-o", other, *VARY, "--frames", "0-110", "--size", "48x27",
                             "--task", "3").returncode, 0)
        (farm / "v003").mkdir()
        (farm / "v003" / "score.json").write_bytes((other / "v003" / "score.json").read_bytes())
        result = run(EXE, "wedge", "--gather", farm)
        self.assertEqual(result.returncode, 2)
        self.assertIn("another wedge", result.stderr)
        (farm / "v003" / "score.json").write_text("{garbage")
        result = run(EXE, "wedge", "--gather", farm)
        self.assertEqual(result.returncode, 2)
        self.assertIn("not a wedge variation's score file", result.stderr)
        result = run(EXE, "wedge", "--gather", self.root / "nowhere")
        self.assertEqual(result.returncode, 2)

    def test_bad_wedges_are_refused_before_any_script_is_written(self):
        farm = self.root / "bad"
        for extra, expected in [(["--vary", "forces[hurricane].strength=1:2:3"], "forces[hurricane]"),
                                (["--vary", "keyframes[6].arrival=40"], "keyframes[6].arrival=40"),
                                (["--vary", "seed=1:2", "--frames", "0-9999"], "--frames"),
                                (["--vary", "seed=1:2", "--rank", "beauty"], "--rank"),
                                (["--vary", "seed=1:2", "--chunk", "4"], "--chunk"),
                                ([], "--vary")]:
            result = run(EXE, "farm", "slurm", self.scene, "-o", farm, "--wedge", *extra)
            self.assertEqual(result.returncode, 2, (extra, result.stderr))
            self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
            self.assertIn(expected, result.stderr)
            self.assertFalse(farm.exists())
        result = run(EXE, "farm", "slurm", self.scene, "-o", farm, "--chunk", "4", "--vary", "seed=1:2")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--wedge", result.stderr)
        result = run(EXE, "wedge", self.scene, "-o", farm, *VARY, "--task", "6")
        self.assertEqual(result.returncode, 2)
        self.assertIn("variations 0-5", result.stderr)


if __name__ == "__main__":
    unittest.main()

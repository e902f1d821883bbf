"""`import keyswarm` end to end (issue 27): documents, fields with the file reader's checks, the
engine's particles as NumPy views, bit for bit what `keyswarm render --ply` writes."""

import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

import keyswarm

SOURCE = pathlib.Path(os.environ["KEYSWARM_SOURCE_DIR"])
EXE = os.environ["KEYSWARM_EXE"]
HOWDY = SOURCE / "resources" / "examples" / "howdy.keyswarm"


def read_ply(path):
    """The vertices of a Keyswarm PLY cache as a NumPy record array."""
    data = pathlib.Path(path).read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    assert header[1] == "format binary_little_endian 1.0", header[1]
    types = {"float": "<f4", "int": "<i4", "uchar": "u1"}
    fields = [(line.split()[2], types[line.split()[1]]) for line in header if line.startswith("property")]
    count = int(next(line for line in header if line.startswith("element vertex")).split()[2])
    return np.frombuffer(data, dtype=np.dtype(fields), count=count, offset=end)


class DocumentTest(unittest.TestCase):
    def test_open_read_and_set_fields(self):
        doc = keyswarm.open(str(HOWDY))
        turbulence = doc.forces["turbulence"]
        self.assertEqual(turbulence.strength, 1.2)
        self.assertEqual(turbulence.kind, "turbulence")
        turbulence.strength = 1.5
        self.assertEqual(doc.forces["turbulence"].strength, 1.5)
        self.assertEqual(doc.get("forces[turbulence].strength"), 1.5)
        # by id and by index: the same item
        self.assertEqual(doc.forces["2"], turbulence)
        self.assertEqual(doc.forces[0], turbulence)
        doc.settings.look.exposure = 2
        self.assertEqual(doc.settings.look.exposure, 2.0)
        self.assertEqual(doc.keyframes["form \"Howdy\""].hold.stiffness, 60.0)
        doc.set("seed", 7)
        self.assertEqual(doc.settings.seed, 7)
        self.assertIn("strength", turbulence.keys())

    def test_bad_values_raise_value_error_with_the_json_path(self):
        doc = keyswarm.open(str(HOWDY))
        with self.assertRaises(ValueError) as caught:
            doc.forces["turbulence"].frequency = -1
        self.assertTrue(str(caught.exception).startswith("forces[0].frequency: "), str(caught.exception))
        with self.assertRaises(ValueError) as caught:
            doc.forces["turbulence"].strength = "strong"
        self.assertIn("forces[0].strength", str(caught.exception))
        with self.assertRaises(ValueError) as caught:
            doc.forces["turbulence"].strength = float("nan")
        self.assertIn("forces[0].strength", str(caught.exception))
        with self.assertRaises(ValueError) as caught:
            doc.keyframes["form \"Howdy\""].arrival = 10  # before activation 55
        self.assertIn("keyframes[0].arrival", str(caught.exception))
        with self.assertRaises(ValueError) as caught:
            doc.forces["turbulence"].kind = "tornado"
        self.assertIn("forces[0].kind", str(caught.exception))
        with self.assertRaises(AttributeError):
            doc.forces["turbulence"].strenght = 1
        with self.assertRaises(KeyError):
            doc.forces["hurricane"]
        with self.assertRaises(ValueError) as caught:
            doc.set("forces[turbulence].nope", 1)
        self.assertIn("unknown field", str(caught.exception))
        # the refused edits changed nothing
        self.assertEqual(doc.forces["turbulence"].strength, 1.2)
        self.assertEqual(doc.keyframes[0].arrival, 130)
        self.assertTrue(issubclass(keyswarm.DocumentError, ValueError))

    def test_garbage_documents_raise_never_crash(self):
        with tempfile.TemporaryDirectory() as tmp:
            for i, text in enumerate([b"", b"{", b"[1, 2]", b"\x00\xff\xfe garbage", b'{"format": "keyswarm"}',
                                      HOWDY.read_bytes()[:700], HOWDY.read_bytes().replace(b'"count": 12000', b'"count": -5')]):
                path = pathlib.Path(tmp) / f"bad{i}.keyswarm"
                path.write_bytes(text)
                with self.assertRaises(ValueError, msg=text[:40]):
                    keyswarm.open(str(path))
            with self.assertRaises(ValueError):
                keyswarm.open(str(pathlib.Path(tmp) / "missing.keyswarm"))
        with self.assertRaises(ValueError):
            keyswarm.loads('{"format": "keyswarm", "version": 1, "forces": [{"id": 1, "kind": "drag", "linear": 1e999}]}')

    def test_add_and_remove_items_and_save(self):
        doc = keyswarm.new(template="empty")
        self.assertEqual(len(doc.forces), 0)
        drag = doc.forces.add(kind="drag", name="air", linear=0.5)
        self.assertEqual(doc.forces["air"].linear, 0.5)
        with self.assertRaises(ValueError):
            doc.forces.add(kind="drag", linear=-3)
        self.assertEqual(len(doc.forces), 1)
        doc.forces.remove(drag)
        self.assertEqual(len(doc.forces), 0)
        howdy = keyswarm.open(str(HOWDY))
        with self.assertRaises(ValueError):  # the position keyframe targets it
            howdy.shapes.remove("Howdy")
        self.assertEqual(len(howdy.shapes), 1)
        with tempfile.TemporaryDirectory() as tmp:
            howdy.forces["turbulence"].strength = 0.75
            out = pathlib.Path(tmp) / "saved.keyswarm"
            howdy.save(str(out))
            self.assertEqual(keyswarm.open(str(out)).forces["turbulence"].strength, 0.75)


class SimulationTest(unittest.TestCase):
    def test_positions_equal_the_ply_of_keyswarm_render_bit_for_bit(self):
        doc = keyswarm.open(str(HOWDY))
        doc.forces["turbulence"].strength = 1.5
        arrival = doc.keyframes["form \"Howdy\""].arrival
        sim = doc.simulate(threads=2)
        sim.step_to(arrival)
        p = sim.particles()
        self.assertEqual(p.frame, arrival)
        with tempfile.TemporaryDirectory() as tmp:
            scene = pathlib.Path(tmp) / "howdy-1.5.keyswarm"
            doc.save(str(scene))
            out = pathlib.Path(tmp) / "out"
            subprocess.run([EXE, "render", str(scene), "-o", str(out), "--ply", "--no-png",
                            "--frames", f"{arrival}-{arrival}", "--threads", "1", "--progress", "none"],
                           check=True)
            ply = read_ply(out / f"frame_{arrival:04d}.ply")
        self.assertEqual(len(ply), len(p))
        for name in ("x", "y", "z", "vx", "vy", "vz"):
            self.assertTrue(np.array_equal(ply[name], getattr(p, name)), name)
        self.assertTrue(np.array_equal(ply["size"], p.sizes))
        self.assertTrue(np.array_equal(ply["id"], p.ids.astype(np.int32)))
        positions = p.positions
        self.assertIs(positions.base, p)  # the engine's buffer, not a copy
        self.assertTrue(np.array_equal(np.stack([ply["x"], ply["y"], ply["z"]], axis=1), positions))
        self.assertTrue(np.array_equal(np.stack([ply["vx"], ply["vy"], ply["vz"]], axis=1), p.velocities))
        # the stats are the command line's
        stats = sim.diagnostics()
        self.assertEqual(stats["frame"], arrival)
        form = next(k for k in stats["keyframes"] if k["kind"] == "position")
        self.assertGreater(form["diagnostics"]["velocitySamples"], 0)

    def test_arrays_are_read_only_views_that_keep_the_engine_alive(self):
        doc = keyswarm.open(str(HOWDY))
        sim = doc.simulate()
        sim.step_to(3)
        p = sim.particles()
        x = p.x
        self.assertIs(x.base, p)
        self.assertFalse(x.flags.owndata)
        self.assertFalse(x.flags.writeable)
        with self.assertRaises(ValueError):
            x[0] = 1.0
        self.assertTrue(np.shares_memory(x, p.x))  # the same buffer every time: no copy
        self.assertEqual(x.dtype, np.float32)
        before = x.copy()
        # stepping on leaves the arrays of frame 3 as they were
        sim.step_to(10)
        self.assertTrue(np.array_equal(x, before))
        self.assertFalse(np.array_equal(sim.particles().y[: len(before)], p.y))
        # the arrays outlive the document and the simulation
        del sim, doc, p
        self.assertTrue(np.array_equal(x, before))

    def test_vector_attributes_are_strided_views_of_one_block(self):
        doc = keyswarm.open(str(HOWDY))
        sim = doc.simulate()
        sim.step_to(3)
        p = sim.particles()
        n = len(p)
        columns = {"positions": ("x", "y", "z"), "velocities": ("vx", "vy", "vz"), "colors": ("r", "g", "b", "a")}
        for name, components in columns.items():
            rows = getattr(p, name)
            self.assertIs(rows.base, p, name)
            self.assertFalse(rows.flags.owndata, name)
            self.assertFalse(rows.flags.writeable, name)
            self.assertEqual(rows.dtype, np.float32, name)
            self.assertEqual(rows.shape, (n, len(components)), name)
            self.assertEqual(rows.strides[0], 4, name)  # particle i to i + 1: one float
            self.assertGreaterEqual(rows.strides[1], 4 * n, name)  # a whole component apart
            with self.assertRaises(ValueError):
                rows[0, 0] = 1.0
            for c, component in enumerate(components):
                column = getattr(p, component)
                self.assertTrue(np.array_equal(rows[:, c], column), component)
                # the very memory of the per-component view: one block, no copy
                self.assertEqual(rows[:, c].__array_interface__["data"][0], column.__array_interface__["data"][0])
            self.assertTrue(np.shares_memory(rows, getattr(p, name)), name)
        positions = p.positions
        before = positions.copy()
        # stepping on leaves the arrays of frame 3 as they were, and they outlive the simulation
        sim.step_to(10)
        self.assertTrue(np.array_equal(positions, before))
        self.assertFalse(np.array_equal(sim.particles().positions[:n], positions))
        del sim, doc, p
        self.assertTrue(np.array_equal(positions, before))

    def test_render_returns_an_image_and_writes_png(self):
        sim = keyswarm.open(str(HOWDY)).simulate()
        image = sim.render(60, 64, 36)
        self.assertEqual(image.shape, (36, 64, 4))
        self.assertEqual(image.dtype, np.float32)
        self.assertGreater(float(image[..., :3].max()), 0.0)
        with tempfile.TemporaryDirectory() as tmp:
            sim.render(60, 64, 36, path=os.path.join(tmp, "f.png"))
            self.assertTrue(pathlib.Path(tmp, "f.png").read_bytes().startswith(b"\x89PNG"))
            with self.assertRaises(ValueError):
                sim.render(60, 64, 36, path=os.path.join(tmp, "f.jpg"))
        with self.assertRaises(ValueError):
            sim.render(100000, 64, 36)
        with self.assertRaises(ValueError):
            sim.render(10, 0, 36)


INTERRUPTED_STEP = r"""
import sys, keyswarm
doc = keyswarm.open(sys.argv[1])
doc.sources[0].count = 150000
sim = doc.simulate(threads=1)
print("stepping", flush=True)
try:
    sim.step_to(sim.last_frame)
    print("finished", flush=True)
except KeyboardInterrupt:
    # Raised by step_to itself: the engine was stopped inside its steps, not after them.
    print("interrupted at frame", sim.frame, flush=True)
sim.step_to(3)  # the simulation is usable again, from frame 0
print("then frame", sim.frame, len(sim.particles()), flush=True)
"""


INTERRUPTED_RENDER = r"""
import sys, keyswarm
doc = keyswarm.open(sys.argv[1])
doc.sources[0].count = 150000
sim = doc.simulate(threads=1)
print("rendering", flush=True)
try:
    sim.render(sim.last_frame, 64, 36)
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
print("then", sim.render(3, 32, 18).shape, flush=True)
"""

INTERRUPTED_EXPORT = r"""
import pathlib, sys, keyswarm
doc = keyswarm.open(sys.argv[1])
doc.sources[0].count = 60000
sim = doc.simulate(threads=1)
out = pathlib.Path(sys.argv[2])
print("exporting", flush=True)
try:
    sim.export(str(out), png=False, ply=True)
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
frames = sorted(out.glob("frame_*.ply"))
print("written", len(frames), sim.last_frame + 1, flush=True)
print("then", sim.render(3, 32, 18).shape, flush=True)
"""


def interrupt(test, script, args, started=None):
    """Runs script; once it printed its first line, sends SIGINT when started() is true (default: a
    second later); returns its lines, its status 0 asserted."""
    process = subprocess.Popen([sys.executable, "-c", script, *args], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    try:
        first = process.stdout.readline().strip()
        if started is None:
            deadline = time.monotonic() + 1.0
            started = lambda: time.monotonic() >= deadline
        for _ in range(600):
            if started() or process.poll() is not None:
                break
            try:
                process.wait(timeout=0.1)
            except subprocess.TimeoutExpired:
                pass
        process.send_signal(signal.SIGINT)
        out, err = process.communicate(timeout=120)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    test.assertEqual(process.returncode, 0, err)
    return [first] + out.strip().splitlines()


class InterruptTest(unittest.TestCase):
    """Ctrl-C while the engine steps with the GIL released: KeyboardInterrupt from step_to, render
    and export, the interpreter alive, the simulation usable again; and `keyswarm wedge` stops with
    status 130, writing no ranking."""

    def test_ctrl_c_in_step_to_raises_keyboard_interrupt(self):
        # Into the steps (150,000 particles to frame 239 take far longer than 1 s).
        lines = interrupt(self, INTERRUPTED_STEP, [str(HOWDY)])
        self.assertEqual(lines, ["stepping", "interrupted at frame 0", "then frame 3 150000"])

    def test_ctrl_c_in_render_raises_keyboard_interrupt(self):
        # Into the steps the render needs (150,000 particles to frame 239 take far longer than 1 s).
        lines = interrupt(self, INTERRUPTED_RENDER, [str(HOWDY)])
        self.assertEqual(lines, ["rendering", "interrupted", "then (18, 32, 4)"])

    def test_ctrl_c_in_export_raises_keyboard_interrupt_between_whole_frames(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = pathlib.Path(tmp) / "out"
            lines = interrupt(self, INTERRUPTED_EXPORT, [str(HOWDY), str(out)],
                              lambda: any(out.glob("frame_*.ply")))
            self.assertEqual(lines[:2], ["exporting", "interrupted"], lines)
            written, total = (int(v) for v in lines[2].split()[1:])
            self.assertGreaterEqual(written, 1)
            self.assertLess(written, total)
            for ply in out.glob("frame_*.ply"):  # whole frames only (QSaveFile)
                self.assertEqual(len(read_ply(ply)), 60000, ply.name)
            self.assertEqual(sorted(p.name for p in out.iterdir() if not p.name.startswith("frame_")),
                             ["manifest.json"])
            self.assertEqual(lines[3], "then (18, 32, 4)")

    def test_ctrl_c_stops_a_wedge_with_status_130(self):
        with tempfile.TemporaryDirectory() as tmp:
            doc = keyswarm.open(str(HOWDY))
            doc.sources[0].count = 60000
            scene = pathlib.Path(tmp) / "heavy.keyswarm"
            doc.save(str(scene))
            out = pathlib.Path(tmp) / "wedge"
            process = subprocess.Popen([EXE, "wedge", str(scene), "-o", str(out), "--vary", "seed=1:4",
                                        "--rank", "travel", "--size", "32x18"],
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            try:
                # Wait until the first variation's frames are being written, then Ctrl-C.
                for _ in range(600):
                    if list(out.glob("v000/*.png")) or process.poll() is not None:
                        break
                    try:
                        process.wait(timeout=0.1)
                    except subprocess.TimeoutExpired:
                        pass
                process.send_signal(signal.SIGINT)
                _, err = process.communicate(timeout=120)
            finally:
                if process.poll() is None:
                    process.kill()
                    process.wait()
            self.assertEqual(process.returncode, 130, err)
            self.assertEqual(err.strip().splitlines()[-1], "keyswarm: interrupted")
            self.assertFalse((out / "wedge.json").exists())
            self.assertFalse((out / "v000" / "score.json").exists())


if __name__ == "__main__":
    unittest.main()

# SPDX-License-Identifier: Apache-2.0
"""Reliability of the command line (docs/reliability.md), one test per reproducer of the
fault run (tests/data/reliability/README.txt): a full disk, killed runs, devices and planted
links lose nothing; hostile .vdb files are refused quickly within bounded memory, with exit 1
(invalid) or 4 (over a limit), never 70 or a signal.

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment.
"""
import json
import os
import resource
import shutil
import signal
import stat
import subprocess
import tempfile
import time
import unittest

import pyopenvdb as vdb

from clay_support import CLAY, EXAMPLES, SRC, Case, clay

DATA = os.path.join(SRC, "tests", "data", "reliability")
DANCER = os.path.join(EXAMPLES, "dancer.model")
JUMP = os.path.join(EXAMPLES, "dancer-jump.anim")
SWAY = os.path.join(EXAMPLES, "dancer-sway.motion.jsonl")
COLLISION = os.path.join(EXAMPLES, "collision-two.model")
TRIPOD = os.path.join(EXAMPLES, "tripod.model")


def limited(*args, file_size=None, memory=8 << 30, timeout=120):
    """Runs clay with at most MEMORY bytes of address space and, if given, files of at most
    FILE_SIZE bytes. SIGXFSZ is set back to its default (Python ignores it, and children
    inherit that), as a shell's `ulimit -f` leaves it: clay itself must turn the limit into
    EFBIG, a write error like a full disk.
    Returns (completed process, seconds)."""
    def limits():
        # AddressSanitizer reserves terabytes of shadow address space at start-up, so a
        # sanitized clay (scripts/sanitize.sh --cli sets CLAY_SANITIZED) runs without the
        # address-space cap; ASan's own allocator reports runaway allocations instead.
        if not os.environ.get("CLAY_SANITIZED"):
            resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
        if file_size is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_DFL)
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_size, file_size))
    start = time.monotonic()
    r = subprocess.run([CLAY, *args], capture_output=True, text=True, timeout=timeout,
                       preexec_fn=limits)
    return r, time.monotonic() - start


def dead_pid():
    """A PID that ran and no longer does."""
    p = subprocess.Popen(["true"])
    p.wait()
    return p.pid


class DiskFull(Case):
    def whole(self, path):
        r = clay("info", path)
        return r.returncode == 0

    def test_a_bake_into_a_full_file_system_exits_3_and_leaves_only_whole_frames(self):
        mnt = tempfile.mkdtemp(prefix="clay-full-")
        self.addCleanup(os.rmdir, mnt)
        if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", mnt],
                          capture_output=True).returncode != 0:
            self.skipTest("cannot mount a tmpfs here (the RLIMIT_FSIZE test covers writes)")
        self.addCleanup(subprocess.run, ["umount", mnt])  # before the rmdir (cleanups: LIFO)
        out = os.path.join(mnt, "d.####.vdb")
        r, _ = limited("bake", DANCER, "--anim", JUMP, "--voxel", "0.5", "--frames", "0-5",
                       "-o", out)
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertIn("No space left on device", r.stderr)
        self.assertIn(mnt, r.stderr)
        names = sorted(os.listdir(mnt))
        self.assertEqual([n for n in names if n.startswith(".")], [])
        self.assertGreater(len(names), 0)
        for n in names:
            self.assertTrue(self.whole(os.path.join(mnt, n)), n)
        # Resuming into the same full disk skips the whole frames and fails again, cleanly.
        r, _ = limited("bake", DANCER, "--anim", JUMP, "--voxel", "0.5", "--frames", "0-5",
                       "-o", out, "--skip-existing")
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertEqual(r.stderr.count("exists, skipped"), len(names))
        self.assertEqual(sorted(os.listdir(mnt)), names)

    def test_a_write_past_the_file_size_limit_exits_3_and_keeps_the_previous_file(self):
        out = self.path("d.vdb")
        with open(out, "w") as f:
            f.write("previous")
        r, _ = limited("bake", DANCER, "--voxel", "0.5", "-o", out, file_size=64 << 10)
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertIn(out, r.stderr)
        self.assertIn("File too large", r.stderr)
        with open(out) as f:
            self.assertEqual(f.read(), "previous")
        self.assertEqual(self.leftovers(), [])

    def test_a_render_on_a_full_disk_exits_3_and_writes_no_picture(self):
        out = self.path("x.png")
        r, _ = limited("render", COLLISION, "--method", "exact", "--width", "200", "--height", "150",
                       "-o", out,
                       file_size=1024)
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertIn(out, r.stderr)
        self.assertFalse(os.path.exists(out))
        self.assertEqual(self.leftovers(), [])

    def test_skip_existing_bakes_a_truncated_or_empty_leftover_again(self):
        out = self.path("s.####.vdb")
        self.ok("bake", DANCER, "--motion", SWAY, "--voxel", "0.5", "--grids", "density",
                "-o", out, "-q")
        good = vdb.read(self.path("s.0002.vdb"), "density").activeVoxelCount()
        with open(self.path("s.0002.vdb"), "r+b") as f:
            f.truncate(os.path.getsize(self.path("s.0002.vdb")) // 2)
        open(self.path("s.0004.vdb"), "w").close()
        r = self.ok("bake", DANCER, "--motion", SWAY, "--voxel", "0.5", "--grids", "density",
                    "-o", out, "--skip-existing")
        self.assertIn("s.0002.vdb is not a whole frame", r.stderr)
        self.assertIn("truncated", r.stderr)
        self.assertIn("s.0004.vdb is not a whole frame", r.stderr)
        self.assertEqual(r.stderr.count("exists, skipped"), 3)
        self.assertEqual(vdb.read(self.path("s.0002.vdb"), "density").activeVoxelCount(), good)
        for i in range(1, 6):
            self.assertTrue(self.whole(self.path(f"s.{i:04d}.vdb")), i)
        # A frame lacking a grid asked for is not finished either.
        r = self.ok("bake", DANCER, "--motion", SWAY, "--voxel", "0.5", "--frames", "1",
                    "--grids", "density,surface", "-o", out, "--skip-existing")
        self.assertIn("no grid 'surface'", r.stderr)


class KilledRuns(Case):
    def test_a_dead_writers_temporary_is_removed_by_the_next_run(self):
        stale = self.path(f".x.vdb.clay-{dead_pid()}-AbCdEf")
        with open(stale, "w") as f:
            f.write("half a frame")
        r = self.ok("bake", TRIPOD, "--voxel", "0.5", "-o", self.path("x.vdb"), "-q")
        self.assertIn("removed " + stale, r.stderr)
        self.assertEqual(self.leftovers(), [])

    def test_kill_9_during_a_bake_then_a_rerun_leaves_no_temporaries(self):
        out = self.path("d.####.vdb")
        args = ["bake", DANCER, "--anim", JUMP, "--voxel", "0.2", "-o", out]
        for after in (0.3, 0.9, 1.7):
            p = subprocess.Popen([CLAY, *args, "--frames", "0-30"], stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL)
            time.sleep(after)
            p.send_signal(signal.SIGKILL)
            p.wait()
        r = self.ok(*args, "--frames", "0-2", "--skip-existing")
        self.assertEqual(self.leftovers(), [], r.stderr)
        for n in os.listdir(self.dir):
            self.assertEqual(clay("info", self.path(n)).returncode, 0, n)


class Targets(Case):
    def test_a_character_device_is_written_not_replaced(self):
        dev = self.path("null")
        if subprocess.run(["mknod", dev, "c", "1", "3"], capture_output=True).returncode:
            self.skipTest("cannot make a device node here")
        self.ok("animate", TRIPOD, os.path.join(EXAMPLES, "tripod.anim"), "-o", dev, "-q")
        self.assertTrue(os.path.exists(dev) and not os.path.isfile(dev))
        self.assertEqual(os.stat(dev).st_rdev, os.makedev(1, 3))

    def test_links_planted_at_predictable_names_are_not_followed(self):
        victim = self.path("precious")
        with open(victim, "w") as f:
            f.write("precious")
        out = self.path("out")
        os.mkdir(out)
        pid = os.getpid()
        for p in range(pid, pid + 2000):
            os.symlink(victim, os.path.join(out, f".x.vdb.tmp-{p}"))
            os.symlink(victim, os.path.join(out, f".x.vdb.clay-{p}-XXXXXX"))
        self.ok("bake", TRIPOD, "--voxel", "0.5", "-o", os.path.join(out, "x.vdb"), "-q")
        with open(victim) as f:
            self.assertEqual(f.read(), "precious")
        self.assertTrue(os.path.isfile(os.path.join(out, "x.vdb")))


    def test_a_link_planted_at_a_frame_name_is_replaced_never_followed(self):
        # Another user's links where a bake will write: to a FIFO (once opened and blocked
        # on), to a file of ours; a device behind a link would have been written the same way.
        fifo, victim = self.path("fifo"), self.path("victim")
        os.mkfifo(fifo)
        with open(victim, "w") as f:
            f.write("victim")
        out = self.path("shot")
        os.mkdir(out)
        os.symlink(fifo, os.path.join(out, "d.0001.vdb"))
        os.symlink(victim, os.path.join(out, "d.0002.vdb"))
        self.ok("bake", TRIPOD, "--frames", "1-2", "--voxel", "0.5", "-o",
                os.path.join(out, "d.####.vdb"), "-q", timeout=60)
        for n in (1, 2):
            frame = os.path.join(out, f"d.000{n}.vdb")
            self.assertFalse(os.path.islink(frame))
            self.assertTrue(os.path.isfile(frame))
        with open(victim) as f:
            self.assertEqual(f.read(), "victim")
        self.assertTrue(stat.S_ISFIFO(os.stat(fifo).st_mode))

    @unittest.skipUnless(os.geteuid() == 0 and shutil.which("setpriv"),
                         "needs root and setpriv to act as another user")
    def test_another_users_links_in_a_shared_directory_never_redirect_a_write(self):
        # A sticky, world-writable shot directory; user 4242 plants a link at every name each
        # command will write, to a file root owns. Every command replaces the links.
        shared = self.path("shared")
        os.mkdir(shared)
        os.chmod(shared, 0o1777)
        os.chmod(self.dir, 0o755)
        victim = self.path("victim")
        with open(victim, "w") as f:
            f.write("victim")
        outputs = {
            "bake": ["bake", TRIPOD, "--voxel", "0.5", "-o", "d.vdb", "-q"],
            "animate": ["animate", TRIPOD, os.path.join(EXAMPLES, "tripod.anim"), "--frames",
                        "0-2", "-o", "t.jsonl", "-q"],
            "mesh": ["mesh", TRIPOD, "--voxel", "0.5", "-o", "m.ply", "-q"],
            "render": ["render", TRIPOD, "--method", "exact", "--width", "64", "--height",
                       "48", "-o", "r.png", "-q"],
            "slice": ["slice", TRIPOD, "--axis", "z", "--size", "200x150", "-o", "s.png", "-q"],
            "tet": ["tet", TRIPOD, "--voxel", "0.5", "-o", "t.vtu", "-q"],
            "volume": ["volume", TRIPOD, "--voxel", "0.5", "-o", "v.csv", "-q"],
        }
        for name, args in outputs.items():
            out = args[args.index("-o") + 1]
            subprocess.run(["setpriv", "--reuid=4242", "--regid=4242", "--clear-groups",
                            "ln", "-s", victim, os.path.join(shared, out)], check=True)
            with self.subTest(command=name):
                r = clay(*args, cwd=shared, timeout=120)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertFalse(os.path.islink(os.path.join(shared, out)))
                self.assertTrue(os.path.isfile(os.path.join(shared, out)))
        with open(victim) as f:
            self.assertEqual(f.read(), "victim")

    def test_every_command_checks_its_output_location_before_the_work(self):
        # `clay volume -o vol/volumes.csv` failed after minutes of work: a missing directory
        # is made, one that cannot be is exit 3 before anything is computed.
        self.ok("volume", TRIPOD, "--voxel", "0.5", "-o", self.path("vol/volumes.csv"), "-q")
        self.assertTrue(os.path.isfile(self.path("vol/volumes.csv")))
        blocker = self.write("file", "not a directory")
        samba = os.path.join(EXAMPLES, "stickleg-samba.anim")
        stickleg = os.path.join(EXAMPLES, "stickleg.model")
        for args in (["volume", stickleg, "--anim", samba, "--voxel", "0.1"],
                     ["bake", stickleg, "--anim", samba, "--voxel", "0.1"],
                     ["mesh", stickleg, "--anim", samba, "--voxel", "0.1"],
                     ["tet", TRIPOD, "--voxel", "0.5"],
                     ["animate", stickleg, samba],
                     ["render", TRIPOD, "--method", "exact"],
                     ["slice", TRIPOD, "--axis", "z"]):
            ext = {"bake": ".####.vdb", "mesh": ".####.ply", "tet": ".vtu",
                   "animate": ".jsonl", "render": ".png", "slice": ".png"}.get(args[0], ".csv")
            with self.subTest(command=args[0]):
                r = self.fails(3, *args, "-o", os.path.join(blocker, "out" + ext), "-q",
                               timeout=60)
                self.assertIn("cannot make directory", r.stderr)
                self.assertNotIn("frame 0", r.stderr)

    def test_a_fifo_at_a_frame_name_is_refused_not_waited_on(self):
        out = self.path("g")
        pattern = os.path.join(out, "d.####.vdb")
        self.ok("bake", TRIPOD, "--frames", "1-3", "--voxel", "0.5", "-o", pattern, "-q")
        os.remove(os.path.join(out, "d.0002.vdb"))
        fifo = os.path.join(out, "d.0002.vdb")
        os.mkfifo(fifo)
        r = self.fails(3, "info", fifo, timeout=30)
        self.assertIn("not a regular file", r.stderr)
        r = self.fails(3, "mesh", pattern, "-o", self.path("m.####.ply"), "-q", timeout=30)
        self.assertIn("not a regular file", r.stderr)
        # --skip-existing takes the FIFO for no whole frame and bakes it again: writing onto a
        # FIFO that no one reads is an error, named, not a hang.
        r = self.fails(3, "bake", TRIPOD, "--frames", "1-3", "--voxel", "0.5", "-o", pattern,
                       "--skip-existing", "-q", timeout=60)
        self.assertIn("no process is reading", r.stderr)
        self.assertTrue(stat.S_ISFIFO(os.stat(fifo).st_mode))
        self.assertEqual(self.leftovers(out), [])

    def test_a_name_of_up_to_255_bytes_can_be_written(self):
        name = "d" * 247 + ".vdb"  # 251 bytes: its temporary's name would be longer
        self.ok("bake", TRIPOD, "--voxel", "0.5", "-o", self.path(name), "-q")
        self.assertTrue(os.path.isfile(self.path(name)))
        self.assertEqual(self.leftovers(), [])


class FrameNumbers(Case):
    """Frame numbers and offsets that would overflow a 32-bit int are refused before any
    work; so are animations of more frames than a script may have."""

    def cache_with_frame(self, n):
        with open(SWAY) as f:
            lines = f.read().splitlines()
        header, first = json.loads(lines[0]), json.loads(lines[1])
        header["model"] = DANCER
        path = self.path(f"c{n}.motion.jsonl")
        with open(path, "w") as f:
            f.write(json.dumps(header) + "\n" + json.dumps(dict(first, frame=n)) + "\n")
        return path

    def test_cache_frames_at_the_ends_of_an_int_are_invalid(self):
        for n in (2**31 - 1, -2**31):
            r = self.fails(1, "bake", DANCER, "--motion", self.cache_with_frame(n), "--voxel", "1",
                           "-o", self.path("x.####.vdb"), "-q")
            self.assertIn("an integer from", r.stderr)
        self.assertEqual([f for f in os.listdir(self.dir) if f.endswith(".vdb")], [])

    def test_an_offset_past_the_last_file_number_is_refused_before_any_file(self):
        r = self.fails(2, "bake", DANCER, "--motion", SWAY, "--voxel", "1", "-o",
                       self.path("x.####.vdb"), "--frame-offset", "2147483647", "-q")
        self.assertIn("--frame-offset 2147483647", r.stderr)
        self.assertEqual([f for f in os.listdir(self.dir) if f.endswith(".vdb")], [])

    def test_animate_is_held_to_the_frames_a_script_may_have(self):
        r = self.fails(2, "animate", DANCER, os.path.join(EXAMPLES, "dancer-jump-hair.anim"),
                       "--frames", "1000000000", "-o", self.path("a.jsonl"), timeout=60)
        self.assertIn("--frames 1000000000", r.stderr)
        self.assertFalse(os.path.exists(self.path("a.jsonl")))


class HostileFrames(Case):
    """Each reproducer, its command and the exit it must give within 8 GB of address space
    (they took 4-20 GB before). Tests assert no timings: a hang is caught by the run's
    timeout, and how fast refusals are is measured in docs/reliability.md."""

    def refused(self, code, *args, text=None):
        r, _ = limited(*args)
        self.assertEqual(r.returncode, code, r.stderr)
        self.assertEqual(r.stdout, "")
        if text:
            self.assertIn(text, r.stderr)
        return r

    def test_hostile_files_are_refused_quickly(self):
        f = lambda name: os.path.join(DATA, name)
        self.refused(1, "info", f("truncated-1024.vdb"), text="truncated")
        self.refused(1, "info", f("info-bitflip-6GB.vdb"), text="corrupt")
        self.refused(1, "info", "--json", f("info-json-invalid-utf8.vdb"))
        for cmd in (["mesh", "-o", self.path("x.ply")], ["render", "-o", self.path("x.png")]):
            self.refused(4, cmd[0], f("mesh-render-tiles-huge.vdb"), *cmd[1:],
                         text="274877906944 active voxels")
        self.refused(1, "mesh", f("mesh-nan-values-exit70.vdb"), "-o", self.path("x.ply"),
                     text="grid 'density' holds nan at voxel (")
        for name in ("slice-component-intmax.vdb", "slice-component-2e28.vdb"):
            self.refused(1, "slice", f(name), "--axis", "z", "--at", "0", "-o",
                         self.path("x.png"), text="grid 'component' holds")
        self.assertEqual(self.leftovers(), [])
        self.assertEqual(os.listdir(self.dir), [])

    def test_every_command_checks_a_vdb_before_openvdb_reads_it(self):
        # render's default camera read OpenVDB's metadata first: 14.6 GB for 1 KB.
        for name in ("truncated-1024.vdb", "info-bitflip-6GB.vdb"):
            f = os.path.join(DATA, name)
            for cmd in (["info"], ["info", "--json"], ["mesh", "-o", self.path("x.ply")],
                        ["render", "-o", self.path("x.png")],
                        ["render", "--fit", "surface", "-o", self.path("x.png")],
                        ["slice", "--axis", "z", "-o", self.path("x.png")],
                        ["tet", "-o", self.path("x.vtu")], ["volume"]):
                with self.subTest(file=name, command=cmd[0]):
                    self.refused(1, cmd[0], f, *cmd[1:], text="truncated or corrupt")
        self.assertEqual(os.listdir(self.dir), [])

    def test_meshing_and_rendering_are_budgeted_before_they_allocate(self):
        # 125,000 leaves of one voxel each: within every frame limit, but meshing it takes
        # about 0.9 GB. Under a 2 GB address-space limit the budget is 1 GB: refused at once.
        g = vdb.FloatGrid()
        g.name = "density"
        g.gridClass = vdb.GridClass.FOG_VOLUME
        a = g.getAccessor()
        for i in range(50):
            for j in range(50):
                for k in range(50):
                    a.setValueOn((8 * i, 8 * j, 8 * k), 1.0)
        f = self.path("leaves.vdb")
        vdb.write(f, grids=[g])
        for cmd in (["mesh", "-o", self.path("x.ply")], ["render", "-o", self.path("x.png")]):
            with self.subTest(command=cmd[0]):
                r, _ = limited(cmd[0], f, *cmd[1:], memory=2 << 30)
                self.assertEqual(r.returncode, 4, r.stderr)
                self.assertIn("125000 leaves", r.stderr)
                self.assertIn("budget", r.stderr)
        self.assertEqual(os.listdir(self.dir), ["leaves.vdb"])

    def test_the_voxel_budget_follows_an_address_space_limit(self):
        # Half of a 2 GB limit, not of the machine's memory: refused with a voxel size that
        # fits, before the sampler allocates.
        r, _ = limited("bake", DANCER, "--voxel", "0.03", "-o", self.path("d.vdb"),
                       memory=2 << 30)
        self.assertEqual(r.returncode, 4, r.stderr)
        self.assertIn("a voxel size of", r.stderr)
        self.assertIn("would fit", r.stderr)
        self.assertEqual(os.listdir(self.dir), [])

    def test_world_coordinates_past_float_are_refused_by_every_command(self):
        # A translation of 1e40: mesh wrote +inf vertices with exit 0, info said 1, render 3.
        f = os.path.join(DATA, "translate-1e40.vdb")
        for cmd in (["info"], ["mesh", "-o", self.path("x.ply")],
                    ["render", "-o", self.path("x.png")],
                    ["slice", "--axis", "z", "-o", self.path("x.png")]):
            with self.subTest(command=cmd[0]):
                self.refused(1, cmd[0], f, *cmd[1:], text="beyond the 1e+15 world units")
        self.assertEqual(os.listdir(self.dir), [])

    def test_a_frame_grid_of_the_wrong_type_or_none_is_invalid_input(self):
        # Exit 1, as invalid data is, not 3: clay farm reruns exit 3 as possibly passing.
        s = vdb.FloatGrid(1.5)
        s.name = "surface"
        s.gridClass = vdb.GridClass.LEVEL_SET
        s.fill((0, 0, 0), (3, 3, 3), -0.5)
        d = vdb.Vec3SGrid()
        d.name = "density"
        d.fill((0, 0, 0), (3, 3, 3), (1, 1, 1))
        vdb.write(self.path("vec3_density.vdb"), grids=[s, d])
        other = vdb.FloatGrid()
        other.name = "other"
        vdb.write(self.path("no_frame_grid.vdb"), grids=[other])
        self.refused(1, "mesh", self.path("vec3_density.vdb"), "-o", self.path("m.ply"),
                     text="grid 'density' is a")
        self.refused(1, "mesh", self.path("no_frame_grid.vdb"), "-o", self.path("m.ply"),
                     text="no float grid 'field'")

    def test_an_eight_byte_file_is_no_vdb_file(self):
        with open(os.path.join(DATA, "truncated-1024.vdb"), "rb") as src:
            head = src.read(8)
        with open(self.path("eight.vdb"), "wb") as f:
            f.write(head)
        self.refused(1, "info", self.path("eight.vdb"), text="truncated")
        self.refused(3, "info", self.path("missing.vdb"))

    def test_a_huge_voxel_size_is_invalid_input_not_a_camera_error(self):
        g = vdb.FloatGrid()
        g.name = "density"
        g.transform = vdb.createLinearTransform(voxelSize=1e300)
        g.fill((0, 0, 0), (10, 10, 10), 1.0)
        g.metadata = {"isovalue": 0.5}
        vdb.write(self.path("huge.vdb"), grids=[g])
        self.refused(1, "render", self.path("huge.vdb"), "-o", self.path("x.png"),
                     text="voxel size of 1e+300")

    def test_metadata_that_is_not_utf8_is_replaced_in_json(self):
        r, _ = limited("info", "--json", os.path.join(DATA, "info-json-latin1-model-path.vdb"))
        self.assertEqual(r.returncode, 0, r.stderr)
        info = json.loads(r.stdout)
        self.assertEqual(info["metadata"]["clay_model"], "caf\ufffd.model")
        r, _ = limited("info", os.path.join(DATA, "info-json-latin1-model-path.vdb"))
        self.assertIn("clay_model: caf\\xe9.model", r.stdout)

    def test_info_escapes_control_characters_from_files(self):
        model = self.path("red\x1b[31m\x07.model")
        shutil.copy(COLLISION, model)
        self.ok("bake", model, "--voxel", "0.5", "-o", self.path("e.vdb"), "-q")
        r = self.ok("info", self.path("e.vdb"))
        self.assertNotIn("\x1b", r.stdout)
        self.assertNotIn("\x07", r.stdout)
        self.assertIn("red\\x1b[31m\\x07.model", r.stdout)
        j = json.loads(self.ok("info", "--json", self.path("e.vdb")).stdout)
        self.assertTrue(j["metadata"]["clay_model"].endswith("red\x1b[31m\x07.model"))


class Scripts(Case):
    """The script and number reproducers: located errors or refusals (exit 1, 2, 3 or 4) in
    seconds, never a hang, an unbounded allocation or undefined behaviour."""

    def test_a_bad_byte_is_reported_without_lexing_the_rest(self):
        # 8 MB of NULs: one error at 1:1, in bounded memory (16 MB took 3.7 GB before; the
        # 2 GB cap here fails the old behaviour with exit 4).
        for name, args in (("nul.model", ["info"]),
                           ("nul.anim", ["animate", DANCER])):
            path = self.path(name)
            with open(path, "wb") as f:
                f.write(b"\0" * (8 << 20))
            extra = ["-o", self.path("a.jsonl")] if args[0] == "animate" else []
            r, _ = limited(*args, path, *extra, memory=2 << 30)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn(path + ":1:1:", r.stderr)

    def test_a_script_over_the_size_limit_is_refused_before_it_is_read(self):
        path = self.path("big.model")
        with open(path, "w") as f:
            f.write("iso 0.5\n" + "x " * (9 << 20))  # 18 MB
        r, _ = limited("info", path, memory=2 << 30)
        self.assertEqual(r.returncode, 4, r.stderr)
        self.assertIn("a script may have", r.stderr)

    def test_a_voxel_estimate_too_large_to_count_is_refused_at_once(self):
        r, _ = limited("bake", os.path.join(DATA, "voxel-estimate-overflow.model"),
                       "--voxel", "1", "-o", self.path("x.vdb"))
        self.assertEqual(r.returncode, 4, r.stderr)
        self.assertIn("would need up to", r.stderr)
        self.assertEqual(os.listdir(self.dir), [])

    def test_absurd_physics_is_an_error_at_its_location(self):
        anim = os.path.join(DATA, "anim-flesh-int64-overflow.anim")
        r, _ = limited("animate", DANCER, anim, "-o", self.path("x.jsonl"))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn(anim + ":1:9: the gravity acceleration must be at most", r.stderr)

    def test_a_coat_too_fine_to_animate_is_refused_before_the_first_frame(self):
        with open(os.path.join(DATA, "anim-coat-steps-1.anim")) as f:
            anim = self.write("coat.anim", "object Dancer\n" + f.read() + "\nend\n")
        # Refused before any frame: the run's timeout (240 s) catches the old behaviour,
        # which generated the coat for over 300 s.
        r, _ = limited("bake", DANCER, "--anim", anim, "--frames", "0-2", "--voxel", "0.5",
                       "-o", self.path("c.####.vdb"), timeout=240)
        self.assertEqual(r.returncode, 4, r.stderr)
        self.assertIn("generating the flesh", r.stderr)
        self.assertIn("use larger coat steps", r.stderr)
        self.assertEqual(os.listdir(self.dir), ["coat.anim"])

    def test_the_did_you_mean_search_is_bounded(self):
        r, _ = limited("info", os.path.join(DATA, "suggest-quadratic.model"))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("did you mean", r.stderr)
        self.assertLess(len(r.stderr), 2000)  # the long names are abbreviated

    def test_smaller_exit_codes(self):
        self.fails(2, "bake", TRIPOD, "--voxel", "0.5", "--max-voxels", "0", "-o",
                   self.path("x.vdb"))
        r = self.fails(3, "info", EXAMPLES)
        self.assertIn("it is a directory", r.stderr)
        self.fails(3, "bake", EXAMPLES, "--voxel", "0.5", "-o", self.path("x.vdb"))
        self.fails(4, "bake", self.write("wide.model", "iso 0.5\nobject O\n  component c\n" +
                                         "".join(f"    point ({i % 300 * 0.1:g},0,0) POV 0.5 1\n"
                                                 for i in range(70000)) + "end\n"),
                   "--voxel", "0.5", "-o", self.path("x.vdb"))

    def test_checking_a_large_motion_cache_shows_progress(self):
        with open(os.path.join(EXAMPLES, "dancer-sway.motion.jsonl")) as f:
            lines = [l for l in f if l.strip()]
        cache = self.path("big.motion.jsonl")
        with open(cache, "w") as f:
            f.write(lines[0])
            n, size = 0, 0
            while size < 40e6:
                frame = json.loads(lines[1 + n % (len(lines) - 1)])
                frame["frame"] = n + 1
                text = json.dumps(frame) + "\n"
                f.write(text)
                size += len(text)
                n += 1
        r = self.ok("bake", DANCER, "--motion", cache, "--frames", "1", "--voxel", "0.5",
                    "-o", self.path("x.vdb"))
        self.assertIn("checking motion cache", r.stderr)
        for pct in ("10%", "50%", "90%"):
            self.assertIn(pct, r.stderr)


if __name__ == "__main__":
    unittest.main()

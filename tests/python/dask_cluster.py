# SPDX-License-Identifier: Apache-2.0
"""A real Dask cluster for tests: `dask scheduler` and `dask worker` processes on 127.0.0.1,
started by the test and stopped by it. Every process has its own process group and dies
with the test process (PR_SET_PDEATHSIG), so a crashed test leaks nothing; no dashboard is
bound anywhere but 127.0.0.1."""

import contextlib
import ctypes
import json
import os
import signal
import subprocess
import sys
import time

import psutil

DASK = [sys.executable, "-m", "dask"]


def _die_with_parent():
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL, 0, 0, 0)


class DaskCluster:
    def __init__(self, directory, workers=2, env=None):
        self.dir = str(directory)
        self.scheduler_file = os.path.join(self.dir, "scheduler.json")
        self.names = [f"w{i + 1}" for i in range(workers)]
        self.env = dict(os.environ, **(env or {}))
        self.procs = {}

    def _start(self, name, args):
        log = open(os.path.join(self.dir, f"{name}.log"), "wb")
        self.procs[name] = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT,
                                            stdin=subprocess.DEVNULL, env=self.env,
                                            start_new_session=True,
                                            preexec_fn=_die_with_parent)
        log.close()

    def start(self, timeout=90):
        with contextlib.suppress(FileNotFoundError):
            os.unlink(self.scheduler_file)
        self._start("scheduler", DASK + [
            "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
            "--dashboard-address", "127.0.0.1:0", "--scheduler-file", self.scheduler_file,
            "--idle-timeout", "900"])
        for name in self.names:
            self._start(name, DASK + [
                "worker", "--scheduler-file", self.scheduler_file, "--nthreads", "1",
                "--nworkers", "1", "--name", name, "--no-dashboard", "--dashboard-address",
                "127.0.0.1:0", "--memory-limit", "0", "--death-timeout", "60", "--host",
                "127.0.0.1", "--local-directory", self.dir])
        deadline = time.monotonic() + timeout
        while not self._scheduler_ready():
            if self.procs["scheduler"].poll() is not None or time.monotonic() > deadline:
                self.stop()
                raise RuntimeError("the dask scheduler did not start: " + self.log("scheduler"))
            time.sleep(0.05)
        from distributed import Client

        self.client = Client(scheduler_file=self.scheduler_file, timeout=timeout)
        self.client.wait_for_workers(len(self.names), timeout=timeout)
        return self

    def _scheduler_ready(self):
        try:
            with open(self.scheduler_file) as f:
                return bool(json.load(f).get("address"))
        except (OSError, ValueError):
            return False

    def log(self, name):
        with open(os.path.join(self.dir, f"{name}.log"), errors="replace") as f:
            return f.read()[-3000:]

    def wait_for_workers(self, n=None, timeout=90):
        self.client.wait_for_workers(n or len(self.names), timeout=timeout)

    def worker_processes(self):
        """{name: psutil.Process} of the worker processes proper (children of the nannies)."""
        out = {}
        for name in self.names:
            nanny = psutil.Process(self.procs[name].pid)
            for child in nanny.children():
                if "resource_tracker" not in " ".join(child.cmdline()):
                    out[name] = child
        return out

    def stop(self, timeout=30):
        client = getattr(self, "client", None)
        if client is not None:
            with contextlib.suppress(Exception):
                client.shutdown()
            with contextlib.suppress(Exception):
                client.close()
        deadline = time.monotonic() + timeout
        for p in self.procs.values():
            try:
                p.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(p.pid, signal.SIGKILL)
                p.wait()

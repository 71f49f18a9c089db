# SPDX-License-Identifier: Apache-2.0
"""Where ``clay farm`` runs its chunks: an existing Dask scheduler (``--scheduler``: an
address such as tcp://host:8786, or the JSON file `dask scheduler --scheduler-file` writes)
or, without one, a local cluster of worker processes on this machine; and the check, before
any chunk, that every worker can run the clay binary."""

from __future__ import annotations

import contextlib
import json
import logging
import os
import shutil
import signal
import threading
from collections.abc import Iterator
from typing import TYPE_CHECKING, Any

from ..errors import IoError, UsageError
from .task import check_program

if TYPE_CHECKING:
    from distributed import Client

#: Who says the errors of this module: what the user ran.
PROGRAM = "clay farm"

#: Seconds to wait for a scheduler to answer, and for the first worker to join it
#: (CLAY_FARM_CONNECT_TIMEOUT overrides it).
CONNECT_TIMEOUT = 30.0


def connect_timeout() -> float:
    text = os.environ.get("CLAY_FARM_CONNECT_TIMEOUT")
    if not text:
        return CONNECT_TIMEOUT
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not (0 < value < float("inf")):
        raise UsageError(f"CLAY_FARM_CONNECT_TIMEOUT={text}: expected seconds (more than 0)",
                         program=PROGRAM)
    return value


def machine_cores() -> int:
    return len(os.sched_getaffinity(0))


@contextlib.contextmanager
def connect(scheduler: str | None, workers: int,
            allowed_failures: int) -> Iterator[tuple[Client, str]]:
    """A distributed.Client on the given scheduler, or on a LocalCluster of `workers`
    single-threaded processes (on 127.0.0.1, no dashboard) that lives for the block; and a
    description for progress. `allowed_failures` is how many lost workers a local task
    survives (an external scheduler keeps its own `distributed.scheduler.allowed-failures`)."""
    import dask
    from distributed import Client, LocalCluster

    if scheduler is not None:
        with _client_of(scheduler) as client:
            assert client.scheduler is not None  # connected
            yield client, f"scheduler {client.scheduler.address}"
        return
    dask.config.set({"distributed.scheduler.allowed-failures": allowed_failures,
                     # Workers forked from a clean single-threaded server start in a second
                     # and close at once (spawn: 1.6-1.8 s and 0.6-0.9 s here); forking this
                     # threaded process itself would be faster still, but not safe.
                     "distributed.worker.multiprocessing-method": "forkserver"})
    # A terminal's Ctrl-C reaches the whole foreground group: the spawned workers inherit
    # SIGINT ignored, so only this process handles it (cancels, then closes the cluster).
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", memory_limit=0,
                               # Its workers' shutdown chatter (heartbeats to a closed
                               # scheduler) is not the user's business; errors are reported.
                               silence_logs=logging.CRITICAL,
                               # The HTTP servers start even without a dashboard, on
                               # 0.0.0.0:8787 unless told: keep them local, on free ports.
                               dashboard_address="127.0.0.1:0",
                               worker_dashboard_address="127.0.0.1:0")
    finally:
        signal.signal(signal.SIGINT, previous)
    try:
        with Client(cluster, timeout=connect_timeout()) as client:
            yield client, f"a local cluster of {workers} worker process{'es' * (workers != 1)}"
    finally:
        cluster.close()


@contextlib.contextmanager
def _client_of(scheduler: str) -> Iterator[Client]:
    if scheduler.endswith(".json") or os.path.isfile(scheduler):
        # Client(scheduler_file=...) waits for a missing file forever: check it first.
        if not os.path.isfile(scheduler):
            raise IoError(f"--scheduler {scheduler}: no such scheduler file (dask scheduler "
                          "--scheduler-file writes it)", program=PROGRAM)
        address = _address_in(scheduler)
        where = f"--scheduler {scheduler} (address {address})"
    elif "://" in scheduler or ":" in scheduler:
        address, where = scheduler, f"--scheduler {scheduler}"
    else:
        raise UsageError(f"--scheduler {scheduler}: expected an address such as "
                         "tcp://host:8786 or a scheduler file (.json)", program=PROGRAM)
    _check_scheme(address, where)
    client = _connect_bounded(address, where)
    with client:
        yield client


def _address_in(path: str) -> str:
    """The scheduler's address in the file `dask scheduler --scheduler-file` writes."""
    try:
        with open(path, encoding="utf-8") as f:
            info = json.load(f)
    except OSError as e:
        raise IoError(f"--scheduler {path}: cannot read: {e.strerror or e}",
                      program=PROGRAM) from None
    except ValueError as e:  # JSON or UTF-8
        raise IoError(f"--scheduler {path}: not a scheduler file (JSON with an address, as "
                      f"dask scheduler --scheduler-file writes): {e}", program=PROGRAM) from None
    address = info.get("address") if isinstance(info, dict) else None
    if not isinstance(address, str) or not address:
        raise IoError(f"--scheduler {path}: not a scheduler file: no \"address\" string (dask "
                      "scheduler --scheduler-file writes it)", program=PROGRAM)
    return address


def _check_scheme(address: str, where: str) -> None:
    """An address Dask cannot speak to (http://, the dashboard's) is a usage error."""
    if "://" not in address:
        return
    from distributed.comm.registry import backends

    scheme = address.split("://", 1)[0]
    if scheme not in backends:
        hint = (" (http:// is the dashboard's; the scheduler listens on tcp://HOST:8786)"
                if scheme in ("http", "https") else "")
        raise UsageError(f"{where}: {scheme}:// is no Dask address: expected "
                         f"{', '.join(s + '://' for s in sorted(backends))}{hint}",
                         program=PROGRAM)


def _connect_bounded(address: str, where: str,
                     timeout: float | None = None) -> Client:
    """A Client on `address` within `timeout` seconds (CONNECT_TIMEOUT), or IoError naming
    it: Dask's own timeout does not bound a peer that accepts and never answers, and a peer
    that is not Dask makes it fail in any way (a 3 EiB buffer sized from an HTTP reply)."""
    from distributed import Client

    limit = connect_timeout() if timeout is None else timeout
    made: dict[str, Any] = {}

    def connect_in_thread() -> None:
        try:
            made["client"] = Client(address, timeout=limit)
        except BaseException as e:  # reported by the caller
            made["error"] = e

    thread = threading.Thread(target=connect_in_thread, name="clay-farm-connect",
                              daemon=True)
    thread.start()
    thread.join(limit + 2)  # Dask's own timeout first, when it works
    if thread.is_alive():
        raise IoError(f"{where}: no answer from the scheduler in {limit:.0f} s (is it a Dask "
                      "scheduler?)", program=PROGRAM)
    error = made.get("error")
    if error is not None:
        if isinstance(error, KeyboardInterrupt):
            raise error
        why = f"{type(error).__name__}: {error}"[:300]
        if isinstance(error, OSError):
            raise IoError(f"{where}: cannot reach the scheduler: {why}",
                          program=PROGRAM) from None
        raise IoError(f"{where}: the peer does not speak Dask's protocol (not a Dask "
                      f"scheduler?): {why}", program=PROGRAM) from None
    client: Client = made["client"]
    return client


def wait_for_workers(client: Client,
                     timeout: float | None = None) -> dict[str, dict[str, Any]]:
    """The scheduler's workers ({address: info}) once at least one has joined."""
    if timeout is None:
        timeout = connect_timeout()
    try:
        client.wait_for_workers(1, timeout=timeout)
    except Exception:
        raise IoError(f"no worker joined the scheduler in {timeout:.0f} s (start some with "
                      "`dask worker ADDRESS`)", program=PROGRAM) from None
    workers: dict[str, dict[str, Any]] = client.scheduler_info()["workers"]
    return workers


def check_here(program: str) -> list[str]:
    """The local cluster's check: its workers are this machine, so no need to ask them."""
    found = program if os.sep in program else shutil.which(program)
    if found and os.access(found, os.X_OK):
        return []
    where = "is not an executable file" if os.sep in program else "is not on PATH"
    return [f"this machine's workers: {program} {where}"]


def check_workers(client: Client, program: str) -> tuple[list[str], set[str]]:
    """Runs `program --version` on every worker. Returns the problems, one line per worker
    that cannot run it (naming the worker, its host and why), and the versions found."""
    names = {a: str(w.get("name", a)) for a, w in client.scheduler_info()["workers"].items()}
    reports = client.run(check_program, program, on_error="return")
    problems: list[str] = []
    versions: set[str] = set()
    for address, r in sorted(reports.items(), key=lambda item: names.get(item[0], item[0])):
        if isinstance(r, BaseException):
            problems.append(f"worker {names.get(address, address)} ({address}): the check "
                            f"failed: {type(r).__name__}: {r}")
        elif r["error"]:
            problems.append(f"worker {r['worker']} on {r['host']} ({address}): {r['error']}")
        else:
            versions.add(r["version"])
    return problems, versions

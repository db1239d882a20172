"""Where the runs of a sweep execute: a local process pool (the default) or a Ray cluster.

`run_unordered(fn, jobs, ...)` yields ``fn(job)`` for every job, in the order they finish. `fn`
must be a module-level function (the workers import it) that returns its job's record and turns
its own errors into records; what fails around it (a worker process that dies, a node that is
lost) is retried on Ray (`retries` times) and then reported by ``on_error(job, exc)``, never
dropped.

Ray (``pip install legato[ray]``): ``ray="local"`` starts a cluster on this machine with
`workers` CPUs, ``ray="auto"`` joins the one `ray start` runs here (or RAY_ADDRESS names), and
any other string is an address (``HOST:6379`` or ``ray://HOST:10001``). Every node needs the same
Legato installed (``pip install legato[ray]`` in the same environment on each machine).
"""
from __future__ import annotations

import multiprocessing as mp
import os
import sys
from collections.abc import Callable, Iterable, Iterator

from legato.errors import InvalidParameterError

__all__ = ["run_unordered", "ray_available"]


def ray_available() -> bool:
    try:
        import ray  # noqa: F401
    except ImportError:
        return False
    return True


def run_unordered(fn: Callable, jobs: Iterable, workers: int | None = None, ray: str | None = None,
                  on_error: Callable | None = None, retries: int = 2, start_method: str | None = None) -> Iterator:
    jobs = list(jobs)
    if workers is not None and workers < 1:
        raise InvalidParameterError(f"workers must be >= 1, got {workers}")
    if ray:
        yield from _ray_map(fn, jobs, workers, ray, on_error, retries)
        return
    workers = workers or os.cpu_count() or 1
    if workers == 1 or len(jobs) <= 1:
        for j in jobs:
            yield _guarded(fn, j, on_error)
        return
    # fork copies the threads' locks: after Ray (its gRPC threads) was imported here, spawn.
    method = start_method or ("spawn" if sys.platform == "darwin" or "ray" in sys.modules else "fork")
    with mp.get_context(method).Pool(min(workers, len(jobs))) as pool:
        yield from pool.imap_unordered(fn, jobs)


def _guarded(fn, job, on_error):
    try:
        return fn(job)
    except Exception as exc:
        if on_error is None:
            raise
        return on_error(job, exc)


def _probe(address: str, timeout: float = 3.0) -> None:
    """A HOST:PORT (or ray://HOST:PORT) with nothing listening fails here, at once (ray.init
    itself would retry for minutes)."""
    import socket

    if address == "auto":
        return
    hostport = address.split("://", 1)[-1]
    host, _, port = hostport.rpartition(":")
    if not host or not port.isdigit():
        raise InvalidParameterError(f"a Ray address is local, auto, HOST:PORT or ray://HOST:PORT, got {address!r}")
    try:
        socket.create_connection((host, int(port)), timeout=timeout).close()
    except OSError as exc:
        raise InvalidParameterError(f"cannot join the Ray cluster at {address!r}: {exc}") from None


def _ray_map(fn, jobs, workers, address, on_error, retries):
    try:
        import ray
    except ImportError:
        raise InvalidParameterError("--ray needs Ray: pip install 'legato[ray]'") from None
    started = False
    if not ray.is_initialized():
        if address == "local":
            ray.init(num_cpus=workers or os.cpu_count() or 1, include_dashboard=False, log_to_driver=False,
                     configure_logging=False)
        else:
            _probe(address)
            try:
                ray.init(address=address, log_to_driver=False, configure_logging=False)
            except (ConnectionError, RuntimeError, ValueError) as exc:
                raise InvalidParameterError(f"cannot join the Ray cluster at {address!r}: {exc}") from None
        started = True
    try:
        task = ray.remote(num_cpus=1, max_retries=retries)(fn)
        pending = {task.remote(j): j for j in jobs}
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                job = pending.pop(ref)
                try:
                    yield ray.get(ref)
                except Exception as exc:  # the task failed `retries` + 1 times: its record says why
                    if on_error is None:
                        raise
                    yield on_error(job, exc)
    finally:
        if started:
            ray.shutdown()

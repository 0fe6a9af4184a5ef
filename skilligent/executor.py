"""Where a campaign's calls run: in this process, on a local process pool, or on a Ray cluster.

Every campaign (``demos``, ``eval``, ``paper``, learning sweeps) hands an executor a module-level
function ``fn(context, item)``, one ``context`` that every call shares, and its items; it gets one
result per item, in the items' order, whatever ran them and however many workers there were. The
context and the items are plain values and bytes (model files as a :mod:`modelio.bundle`, never
model objects), so what a worker loads it validates there.

A worker that dies (killed, out of memory) loses only the item it was running: the item runs again
once, alone (so that an innocent neighbour is not blamed twice), and if it dies again its result is
a :class:`Failed` with the cause. An exception raised by ``fn`` is not retried: the same inputs
raise it again, so it stops the campaign and reaches the caller. Ctrl-C stops the workers (no
process is left behind) and raises :class:`Interrupted` with the results finished by then.
"""
from __future__ import annotations

import multiprocessing
import os
import signal
import threading
from collections import deque
from contextlib import contextmanager
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any, Callable, Sequence

OnResult = Callable[[Any, Any], None]  # (item, result), as each item finishes
POLL = 0.2  # s: how often the pool's wait looks for a Ctrl-C (see _ctrl_c_between_waits)
CLUSTER_EXTRA = "pip install -e '.[cluster]'"


@dataclass(frozen=True)
class Failed:
    """The result of an item whose worker died twice."""

    cause: str


class Interrupted(KeyboardInterrupt):
    """Ctrl-C during a campaign; ``results`` holds the items finished by then, in the items' order,
    and ``indices`` which items they are."""

    def __init__(self, results: list, indices: list[int] | None = None):
        super().__init__(f"interrupted after {len(results)} items")
        self.results = results
        self.indices = list(range(len(results))) if indices is None else indices


class ClusterUnavailable(RuntimeError):
    """``--cluster`` asked for, but Ray is not installed or the cluster cannot be reached."""


class Executor:
    """Runs ``fn(context, item)`` for every item. Subclasses implement :meth:`_run`."""

    name = "executor"

    def __init__(self, workers: int | None = None):
        self.workers = max(1, int(workers or os.cpu_count() or 1))

    def map(self, fn: Callable, items: Sequence, context: Any = None, on_result: OnResult | None = None) -> list:
        """``fn(context, item)`` for every item; results in the items' order. ``on_result(item,
        result)`` is told as each one finishes (in any order)."""
        items = list(items)
        results: dict[int, Any] = {}

        def finished(i: int, result: Any) -> None:
            results[i] = result
            if on_result:
                on_result(items[i], result)

        try:
            self._run(fn, items, context, finished)
        except KeyboardInterrupt:
            done = sorted(results)
            raise Interrupted([results[i] for i in done], done) from None
        return [results[i] for i in range(len(items))]

    def _run(self, fn, items, context, finished: Callable[[int, Any], None]) -> None:
        raise NotImplementedError

    def close(self) -> None:
        """Release what the executor started (nothing, for the local ones)."""

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def describe(self) -> str:
        return f"{self.name}, {self.workers} worker{'s' if self.workers > 1 else ''}"


class SerialExecutor(Executor):
    """Every call in this process, one after the other (``--workers 1``)."""

    name = "serial"

    def __init__(self):
        super().__init__(1)

    def _run(self, fn, items, context, finished) -> None:
        for i, item in enumerate(items):
            finished(i, fn(context, item))


class PoolExecutor(Executor):
    """A local process pool of ``workers`` spawned processes.

    At most ``workers`` items are in flight, so that when a worker dies the suspects are the items
    that were running; each runs again alone before anything else is started. The context goes
    with every call (pickling a bundle of a few MB takes milliseconds, an episode seconds); sent
    once through the pool's initializer instead, it left the pool waiting forever on a worker
    that died while starting.
    """

    name = "pool"

    def _run(self, fn, items, context, finished) -> None:
        with _ctrl_c_between_waits() as interrupted:
            self._run_pool(fn, items, context, finished, interrupted)

    def _run_pool(self, fn, items, context, finished, interrupted: Callable[[], bool]) -> None:
        todo = deque(range(len(items)))
        again: deque[int] = deque()  # items whose worker died once: each runs alone
        pool = self._pool()
        running: dict = {}
        try:
            while todo or again or running:
                if interrupted():
                    raise KeyboardInterrupt
                if again:
                    if not running:
                        i = again.popleft()
                        running[pool.submit(fn, context, items[i])] = (i, True)
                else:
                    while todo and len(running) < self.workers:
                        i = todo.popleft()
                        running[pool.submit(fn, context, items[i])] = (i, False)
                # The workers as they are now: once the pool breaks, it forgets them.
                workers = list(getattr(pool, "_processes", {}).values())  # the pool keeps no public handle
                done, _ = wait(running, timeout=POLL, return_when=FIRST_COMPLETED)
                broken, twice = False, []
                for future in done:
                    i, alone = running.pop(future)
                    try:
                        finished(i, future.result())
                    except BrokenProcessPool:
                        broken = True
                        (twice if alone else again).append(i)
                if broken:  # the items still running failed with the pool: each runs again alone
                    again.extend(i for i, _ in running.values())
                    running.clear()
                    # The broken pool's survivors are stopped, not waited for: shutdown(wait=True)
                    # can wait forever on a survivor blocked on the pool's queue (seen once on CI).
                    # The dead worker's exit code is read from its process handle all the same.
                    _stop(pool)
                    for i in twice:
                        finished(i, Failed(f"worker died twice ({_death(workers)})"))
                    if interrupted():  # a Ctrl-C at the terminal reaches the workers too
                        raise KeyboardInterrupt
                    pool = self._pool()
        except BaseException:
            _stop(pool)
            raise
        pool.shutdown(wait=True)
        if interrupted():  # pressed after the last wait: still a Ctrl-C
            raise KeyboardInterrupt

    def _pool(self) -> ProcessPoolExecutor:
        # Spawned, not forked: a fork of a process whose OpenMP (scikit-learn's k-means, BLAS) has
        # already run hangs in the child's first parallel region; a spawned worker starts clean.
        return ProcessPoolExecutor(max_workers=self.workers, mp_context=multiprocessing.get_context("spawn"))


@contextmanager
def _ctrl_c_between_waits():
    """Ctrl-C, while the block runs in the main thread, sets a flag that the block reads between
    waits (yielded: a function that tells whether it is set), instead of raising wherever the main
    thread is. Raised inside ``concurrent.futures.wait``, a KeyboardInterrupt can leave a future's
    lock held; the pool's manager thread then blocks on it and the interpreter's exit waits for
    that thread forever (seen on CI: all threads parked, exit code never returned)."""
    if threading.current_thread() is not threading.main_thread():
        yield lambda: False
        return
    flag = threading.Event()
    previous = signal.signal(signal.SIGINT, lambda signum, frame: flag.set())
    try:
        yield flag.is_set
    finally:
        signal.signal(signal.SIGINT, previous)


def _death(workers) -> str:
    """How a pool's dead worker ended, as the operating system tells it (e.g. "killed by SIGKILL",
    which is also what the kernel's out-of-memory killer sends)."""
    import signal

    codes = [p.exitcode for p in workers if p.exitcode]
    for code in codes:
        if code < 0:
            try:
                return f"killed by {signal.Signals(-code).name}"
            except ValueError:
                return f"killed by signal {-code}"
    return f"exit code {codes[0]}" if codes else "ended abruptly"


def _stop(pool: ProcessPoolExecutor) -> None:
    """Stop a pool now: its workers are terminated, not waited for (Ctrl-C must act at once and
    leave no process behind)."""
    processes = list(getattr(pool, "_processes", {}).values())  # the pool keeps no public handle
    for p in processes:
        if p.is_alive():
            p.terminate()
    pool.shutdown(wait=False, cancel_futures=True)
    for p in processes:
        p.join(timeout=5)


def _ray_call(fn: Callable, context: Any, item: Any) -> Any:
    return fn(context, item)


class RayExecutor(Executor):
    """Calls as Ray tasks: on a local Ray started here (``address="auto"`` with no ``RAY_ADDRESS``),
    or on an existing cluster (``ray://HOST:PORT``, or ``RAY_ADDRESS``). The context is put into
    Ray's object store once. A task whose worker dies is retried once by Ray; a second death is a
    :class:`Failed`. Ray's own processes stop on :meth:`close` if this executor started them."""

    name = "ray"

    def __init__(self, address: str = "auto", workers: int | None = None):
        try:
            import ray
        except ImportError:
            raise ClusterUnavailable(f"--cluster needs Ray, an optional extra: {CLUSTER_EXTRA}") from None
        self._ray = ray
        self._started = False
        if not ray.is_initialized():
            kwargs = dict(include_dashboard=False, log_to_driver=False, configure_logging=False)
            try:
                if address == "auto" and not os.environ.get("RAY_ADDRESS"):
                    ray.init(num_cpus=workers or os.cpu_count(), **kwargs)
                else:
                    ray.init(address=None if address == "auto" else address, **kwargs)
            except (ConnectionError, RuntimeError, ValueError) as err:
                raise ClusterUnavailable(f"cannot reach the Ray cluster at {address}: {err}") from None
            self._started = True
        super().__init__(int(ray.cluster_resources().get("CPU", 1)))

    def _run(self, fn, items, context, finished) -> None:
        ray = self._ray
        task = ray.remote(_ray_call).options(max_retries=1, retry_exceptions=False)
        shared = ray.put(context)
        refs = {task.remote(fn, shared, item): i for i, item in enumerate(items)}
        pending = list(refs)
        try:
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                for ref in done:
                    try:
                        result = ray.get(ref)
                    except ray.exceptions.RayTaskError as err:  # fn raised: the caller's error, as raised
                        raise (err.cause if isinstance(err.cause, BaseException) else err) from None
                    except ray.exceptions.RayError as err:  # the worker or its node died, twice
                        result = Failed(f"worker died twice ({type(err).__name__})")
                    finished(refs[ref], result)
        except BaseException:
            for ref in pending:
                ray.cancel(ref, force=True)
            raise

    def close(self) -> None:
        if self._started:
            self._ray.shutdown()
            self._started = False


def make_executor(workers: int | None = None, cluster: str | None = None) -> Executor:
    """The executor a campaign asked for: Ray if ``cluster`` is given (``auto`` or an address),
    else in this process for one worker, else a local pool of ``workers`` (every core by default)."""
    if cluster:
        return RayExecutor(cluster, workers)
    pool = PoolExecutor(workers)  # starts nothing until it maps
    return SerialExecutor() if pool.workers == 1 else pool

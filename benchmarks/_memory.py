"""Resident memory of this process, as the benchmarks that watch it read it."""
from __future__ import annotations

import resource


def rss_mb() -> float:
    """Resident memory now, MiB (the peak from getrusage where /proc is not there)."""
    try:
        with open("/proc/self/status") as handle:
            for line in handle:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0

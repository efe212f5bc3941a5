"""pytest plugin of scripts/nbval.sh: every notebook must run on one pytest-xdist worker.

Loaded with ``-p nbval_workers`` (``scripts/`` on ``PYTHONPATH``).  nbval runs the
cells of a notebook in order in one kernel, so ``--dist loadfile`` must send all
of a notebook's cells to the same worker.  In the xdist controller this records
which worker reported each cell and, at the end of the session, fails the run
(exit status 1) if the cells of one file were reported by more than one worker,
or if no worker report was seen although tests ran, or if fewer distinct tests
were reported than collected (xdist runs a duplicated node id once, silently).
"""
from __future__ import annotations

from collections import defaultdict

_seen: dict[str, set[str]] = defaultdict(set)
_reported: set[str] = set()


def record(nodeid: str, worker: str) -> None:
    """Note that ``worker`` ran the test ``nodeid`` (``path::Cell k``)."""
    _seen[nodeid.split("::", 1)[0]].add(worker)
    _reported.add(nodeid)


def verdict(seen: dict[str, set[str]], tests_ran: bool, collected: int | None = None,
            reported: int | None = None) -> tuple[bool, list[str]]:
    """``(ok, lines)``: whether every file ran on one worker (and every collected test
    was reported, if the counts are given), and the lines to report."""
    if collected is not None and reported is not None and reported != collected:
        # e.g. two notebooks whose cells got the same node ids: xdist would run one of them only
        return False, [f"[nbval-workers] FAILED: {collected} tests collected but {reported} distinct "
                       "node ids reported (duplicate node ids?)"]
    if not seen:
        return (not tests_ran), ([] if not tests_ran else
                                 ["[nbval-workers] FAILED: no report from an xdist worker (run with -n N)"])
    split = {f: sorted(w) for f, w in seen.items() if len(w) > 1}
    if split:
        return False, [f"[nbval-workers] FAILED: the cells of {f} ran on {', '.join(w)}" for f, w in sorted(split.items())]
    used = sorted({w for ws in seen.values() for w in ws})
    return True, [f"[nbval-workers] ok: each of the {len(seen)} notebooks ran on one worker "
                  f"({len(used)} workers used)"]


def pytest_runtest_logreport(report):
    node = getattr(report, "node", None)          # set by xdist in the controller only
    if node is not None and (report.when == "call" or report.failed):
        record(report.nodeid, node.gateway.id)


def pytest_sessionfinish(session, exitstatus):
    if hasattr(session.config, "workerinput"):     # an xdist worker: the controller decides
        return
    ok, lines = verdict(_seen, session.testscollected > 0, session.testscollected, len(_reported))
    session.config._nbval_workers_lines = lines
    if not ok and session.exitstatus == 0:
        session.exitstatus = 1


def pytest_terminal_summary(terminalreporter):
    for line in getattr(terminalreporter.config, "_nbval_workers_lines", []):
        terminalreporter.write_line(line)

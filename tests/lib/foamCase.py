"""The case tests' checks: one PASS/FAIL line per check in the format
that Alltest counts. The readers (.dat tables, VTK, the internalField of
an ASCII vol field, numbers from a log) are etc/python/fdemCase.py's,
imported here for the checks.
"""
import os
import re
import sys


# The readers are the project's one module (etc/python/fdemCase.py)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', 'etc', 'python'))
from fdemCase import (  # noqa: E402,F401
    dat_rows, last_match, last_vtu, probes, read_internal_field, read_vtu, rows, series)


class checks:
    """Collects PASS/FAIL lines; exit status is the number of failures."""

    def __init__(self, name):
        self.name = name
        self.failed = 0

    def close(self, label, value, target, tol, relative=True, unit=''):
        """Assert |value - target| <= tol (relative to |target| if asked)."""
        err = abs(value - target)
        if relative:
            err /= abs(target)
        ok = err <= tol
        kind = 'rel' if relative else 'abs'
        self.report(ok, f'{label}: {value:.6g}{unit} vs {target:.6g}{unit}, '
                        f'{kind} err {err:.3g} (tol {tol:g})')

    def true(self, label, ok, detail):
        self.report(ok, f'{label}: {detail}')

    def refused(self, label, case, log, needles, banner='FOAM FATAL'):
        """Assert a bad-input run (its exit status in case/exitStatus, its
        output in case/log) stopped non-zero with an OpenFOAM fatal error
        (banner) whose text holds every one of needles."""
        status = int(open(os.path.join(case, 'exitStatus')).read())
        text = open(os.path.join(case, log)).read()
        ok = status != 0 and banner in text and all(n in text for n in needles)
        self.report(ok, f'{label}: exit status {status}; {banner} naming '
                        f'{list(needles)}: {ok}')

    def report(self, ok, text):
        if not ok:
            self.failed += 1
        print(f'{"PASS" if ok else "FAIL"} {self.name}.{text}')
        sys.stdout.flush()

    def exit(self):
        sys.exit(min(self.failed, 100))

"""Small readers for OpenFOAM ASCII case data, used by the case tests.

Only what the checks need: the internalField of a vol field written in
ASCII, numbers from a solver log, and one PASS/FAIL line per check in the
format that Alltest counts.
"""
import os
import re
import sys


def read_internal_field(path):
    """Values of internalField: a list of floats or of float tuples."""
    text = open(path).read()
    m = re.search(r'internalField\s+(uniform|nonuniform)\s+', text)
    if not m:
        raise ValueError(f'{path}: no internalField')
    rest = text[m.end():]
    if m.group(1) == 'uniform':
        raise ValueError(f'{path}: internalField is uniform')
    m2 = re.match(r'List<(\w+)>\s*(\d+)\s*\(', rest)
    if not m2:
        raise ValueError(f'{path}: cannot parse the nonuniform list')
    n = int(m2.group(2))
    body = rest[m2.end():]
    if m2.group(1) == 'scalar':
        vals = [float(v) for v in body.split(None, n)[:n]]
    else:
        vals = [tuple(float(c) for c in t.split())
                for t in re.findall(r'\(([^()]*)\)', body)[:n]]
    if len(vals) != n:
        raise ValueError(f'{path}: {len(vals)} values for {n} listed')
    return vals


def dat_rows(path):
    """Rows of a function object's .dat table (writeFile format: comment
    header whose last '# Time ...' line names the columns) as dicts keyed
    by those names."""
    names, rows = None, []
    for line in open(path):
        if line.startswith('#'):
            p = line[1:].split()
            if p and p[0] == 'Time':
                names = p
        elif line.strip():
            rows.append(dict(zip(names, [float(v) for v in line.split()])))
    return rows


def last_match(path, pattern):
    """Last float captured by pattern (one group) in a log file."""
    found = re.findall(pattern, open(path).read())
    if not found:
        raise ValueError(f'{path}: no line matches {pattern!r}')
    return float(found[-1])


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

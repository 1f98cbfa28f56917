"""Readers of a case's results, one module for the tutorials' scripts, the
pictures and the tests' checks (on PYTHONPATH after `. etc/bashrc`, so a
copied tutorial finds it too).

Tables: the function objects' .dat files and the probes (OpenFOAM's writeFile format: a
comment header whose last '# Time ...' line names the columns), over all
start-time folders (a restart's rows replace those they overlap).
VTK: the series (.pvd) and its files, read by VTK's own XML reader.
OpenFOAM fields: the internalField of an ASCII vol field. Logs: the last
number a pattern captures.
"""
import glob
import os
import re
from collections.abc import Mapping


# ------------------------------------------------------------------ tables

def dat_rows(path):
    """Rows of one .dat table as dicts keyed by the column names."""
    names, rows = None, []
    for line in open(path):
        if line.startswith('#'):
            p = line[1:].split()
            if p and p[0] == 'Time':
                names = p
        elif line.strip():
            rows.append(dict(zip(names, [float(v) for v in line.split()])))
    return rows


def _start_dirs(case, fo):
    def num(d):
        try:
            return float(os.path.basename(d))
        except ValueError:
            return -1.0
    return sorted(glob.glob(os.path.join(case, 'postProcessing', fo, '*')), key=num)


def rows(case, name, fo='fdemSolid'):
    """Rows (dicts) of postProcessing/<fo>/<t>/<name>.dat over all start
    times in order, a restart's replacing the ones it overlaps"""
    name = name if name.endswith('.dat') else name + '.dat'
    out = []
    for d in _start_dirs(case, fo):
        f = os.path.join(d, name)
        if not os.path.exists(f):
            continue
        these = dat_rows(f)
        if these:
            out = [r for r in out if r['Time'] < these[0]['Time']] + these
    return out


def table(case, name, fo='fdemSolid'):
    """The same as columns: a dict of numpy arrays keyed by the names"""
    import numpy as np
    r = rows(case, name, fo)
    if not r:
        raise RuntimeError(f'no rows in postProcessing/{fo}/*/{name}')
    keys = list(r[-1])
    r = [x for x in r if all(k in x for k in keys)]
    return {k: np.array([x[k] for x in r]) for k in keys}


def probes(case, field='p', fo='probes'):
    """Rows [time, probe 0, probe 1, ...] of a scalar field's probes
    (postProcessing/<fo>/<t>/<field>), all start times in order, a
    restart's rows replacing the ones they overlap"""
    out = []
    for d in _start_dirs(case, fo):
        f = os.path.join(d, field)
        if not os.path.exists(f):
            continue
        these = [[float(v) for v in line.split()] for line in open(f)
                 if not line.startswith('#') and len(line.split()) > 1]
        if these:
            out = [r for r in out if r[0] < these[0][0]] + these
    return out


# --------------------------------------------------------------------- VTK

def series(case, name='fdemSolid'):
    """[(time, path)] of VTK/<name>.pvd, in time order"""
    pvd = os.path.join(case, 'VTK', name + '.pvd')
    if not os.path.exists(pvd):
        raise RuntimeError(f'no VTK/{name}.pvd')
    out = [(float(m.group(1)), os.path.join(case, 'VTK', m.group(2)))
           for m in re.finditer(r'timestep="([^"]+)"[^>]*file="([^"]+)"', open(pvd).read())]
    if not out:
        raise RuntimeError(f'VTK/{name}.pvd lists no file')
    return sorted(out)


def nearest(frames, t):
    """The (time, path) of frames nearest to time t"""
    return min(frames, key=lambda f: abs(f[0] - t))


def last_vtu(case, name='fdemSolid'):
    """The path of the series' last file"""
    return series(case, name)[-1][1]


def read_vtu(path):
    """The vtkUnstructuredGrid of a .vtu (VTK's XML reader)"""
    import vtk
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


class _vtuArrays(Mapping):
    """The arrays of a .vtu, each turned into a list when first asked for"""

    def __init__(self, arrays):
        self._arrays = arrays
        self._lists = {}

    def __getitem__(self, name):
        if name not in self._lists:
            v = self._arrays[name]
            self._lists[name] = list(map(tuple, v.tolist())) if v.ndim > 1 else v.tolist()
        return self._lists[name]

    def __iter__(self):
        return iter(self._arrays)

    def __len__(self):
        return len(self._arrays)


def vtu_arrays(path):
    """A .vtu as plain lists by the names its XML uses: 'Points' (tuples),
    'connectivity', 'offsets' (each cell's end), 'types', every point and
    cell array (tuples where it has several components) and the field
    data ('TimeValue'); read by VTK's XML reader, each list made when
    first used"""
    import numpy as np
    g = read_vtu(path)
    out = {}
    if g.GetPoints() is not None:
        out['Points'] = _np(g.GetPoints().GetData())
    cells = g.GetCells()
    some = cells is not None and g.GetNumberOfCells() > 0
    empty = np.zeros(0, dtype=int)
    out['connectivity'] = _np(cells.GetConnectivityArray()) if some else empty
    out['offsets'] = _np(cells.GetOffsetsArray())[1:] if some else empty
    out['types'] = _np(g.GetCellTypesArray()) if some else empty
    for data in (g.GetPointData(), g.GetCellData(), g.GetFieldData()):
        for k in range(data.GetNumberOfArrays()):
            a = data.GetAbstractArray(k)
            if a is not None and a.IsNumeric():
                out[a.GetName()] = _np(a)
    return _vtuArrays(out)


def _np(a):
    from vtk.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(a)


def cell_array(g, name):
    """Cell data array name as floats (None if absent)"""
    a = g.GetCellData().GetArray(name)
    return None if a is None else _np(a).astype(float)


def point_array(g, name):
    """Point data array name as floats (None if absent)"""
    a = g.GetPointData().GetArray(name)
    return None if a is None else _np(a).astype(float)


def simplices(g):
    """Cells of one kind (triangles or tetrahedra): point indices per cell"""
    n = g.GetCell(0).GetNumberOfPoints() if g.GetNumberOfCells() else 3
    return _np(g.GetCells().GetData()).reshape(-1, n + 1)[:, 1:]


def reference_points(g):
    """The points where they were at the start: current less 'displacement'"""
    pts = _np(g.GetPoints().GetData()).astype(float)
    u = point_array(g, 'displacement')
    return pts - u if u is not None else pts


def component(name, g, array='stress'):
    """Component 'xx', 'yy', ... of a tensor cell array, 9 components or 6
    (xx yy zz xy yz xz)"""
    a = cell_array(g, array)
    nine = {'xx': 0, 'xy': 1, 'xz': 2, 'yy': 4, 'yz': 5, 'zz': 8}
    six = {'xx': 0, 'yy': 1, 'zz': 2, 'xy': 3, 'yz': 4, 'xz': 5}
    return a[:, (nine if a.shape[1] == 9 else six)[name]]


# ------------------------------------------------------- OpenFOAM and logs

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


def last_match(path, pattern):
    """Last float captured by pattern (one group) in a log file."""
    found = re.findall(pattern, open(path).read())
    if not found:
        raise ValueError(f'{path}: no line matches {pattern!r}')
    return float(found[-1])

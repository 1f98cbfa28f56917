"""Case test of the microstructure tools (applications/utilities/microstructure):
synthetic images with known truth through the image / CT route (2D and 3D),
the stochastic S2 reconstruction, Voronoi grains with pores (2D disc, 3D
box), the meshes read back, fdemSolidFoam on a generated porous disc, bad
input, and the pictures.

Tolerances (issue 12): porosity 0.01 absolute, grain count and mean grain
size 5 % relative, S2 error below the reconstruction's tolerance (0.05);
every mesh element in exactly one grain group; no element spans two grains
(the element's centroid lies in the grain it is given, and in the Voronoi
meshes every grain-boundary facet lies within one element size h of the
exact bisector of its two seeds).

Usage: check.py RUN_DIR
"""
import glob
import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np
from scipy.spatial import cKDTree

here = os.path.dirname(os.path.abspath(__file__))
project = os.path.abspath(os.path.join(here, '..', '..', '..'))
tools_dir = os.path.join(project, 'applications', 'utilities', 'microstructure')
sys.path.insert(0, os.path.join(project, 'tests', 'lib'))
sys.path.insert(0, tools_dir)
from foamCase import checks
from fdemMicro import domain, mshio, s2, synthetic, tools

run = sys.argv[1]
c = checks('microstructure')
quiet = lambda *a: None
timing = {}


def timed(name, f, *a, **k):
    t = time.time()
    r = f(*a, **k)
    timing[name] = time.time() - t
    return r


def check_mesh_file(label, path, mesh, truth_id):
    """Read the .msh back: every cell in one grain group named grainK; its
    centroid in the grain it is given (truth_id(centroids) = the input id of
    the element's grain)."""
    m = mshio.read_msh22(path)
    dim = mesh.dim
    ctype = 2 if dim == 2 else 4
    cells = [e for e in m['elements'] if e[0] == ctype]
    names_ok = all(len(t) >= 1 and m['names'].get((dim, t[0]), '') == f'grain{t[0]}' for _, t, _ in cells)
    keys = set(tuple(sorted(n)) for _, _, n in cells)
    ok = names_ok and len(cells) == len(mesh.T) and len(keys) == len(cells)
    c.true(f'{label}.grainIds', ok,
           f'{len(cells)} cells read back, each in one grain group grainK: {names_ok}, '
           f'written once: {len(keys) == len(cells)}')
    grain = np.array([t[0] for _, t, _ in cells])
    cent = np.array([m['X'][n].mean(axis=0) for _, _, n in cells])[:, :dim]
    expected = mesh.original_id[grain - 1]
    found = truth_id(cent)
    # a void element filled to bridge a vertex-only contact has its centroid
    # in the pore space (found 0), never in another grain
    wrong = int(((found != expected) & (found != 0)).sum())
    bridges = int((found == 0).sum())
    c.true(f'{label}.noElementSpansTwoGrains', wrong == 0 and bridges == mesh.bridged,
           f'{wrong} of {len(cells)} elements with their centroid in another grain (0 allowed); '
           f'{bridges} in the pore space = the {mesh.bridged} bridging a vertex contact')
    return m


def check_bisectors(label, mesh, seeds):
    """Grain-boundary facets of a Voronoi mesh within h of the bisector of
    their two grains' seeds."""
    loc = mesh._local_facets(mesh.dim)
    f = np.sort(np.concatenate([mesh.T[:, list(k)] for k in loc]), axis=1)
    own = np.tile(np.arange(len(mesh.T)), len(loc))
    order = np.lexsort(f.T[::-1])
    f, own = f[order], own[order]
    same = np.all(f[1:] == f[:-1], axis=1)
    a, b = own[:-1][same], own[1:][same]
    ga, gb = mesh.grain[a], mesh.grain[b]
    inter = ga != gb
    sa, sb = seeds[mesh.original_id[ga[inter] - 1] - 1], seeds[mesh.original_id[gb[inter] - 1] - 1]
    cen = mesh.X[f[:-1][same][inter]].mean(axis=1)[:, :mesh.dim]
    n = sb - sa
    dist = np.abs(np.einsum('ij,ij->i', cen - 0.5*(sa + sb), n))/np.linalg.norm(n, axis=1)
    c.true(f'{label}.grainBoundaryOnBisector', dist.max() <= mesh.h,
           f'{inter.sum()} grain-boundary facets, farthest {dist.max()/mesh.h:.3f} h from the exact '
           f'Voronoi bisector (mean {dist.mean()/mesh.h:.3f} h; tol 1 h)')


def label_lookup(labels, pixel_size):
    def f(cent):
        idx = np.clip(np.floor(cent[:, ::-1]/pixel_size).astype(int), 0, np.array(labels.shape) - 1)
        return labels[tuple(idx.T)]
    return f


def seed_lookup(seeds, void=None):
    tree = cKDTree(seeds)
    gid = np.arange(1, len(seeds) + 1)
    if void is not None:
        gid[np.asarray(void, bool)] = 0
    return lambda cent: gid[tree.query(cent)[1]]


def pictures_written(label, paths):
    ok = [os.path.isfile(p) and open(p, 'rb').read(8) == b'\x89PNG\r\n\x1a\n' and os.path.getsize(p) > 5000
          for p in paths]
    c.true(f'{label}.pictures', all(ok),
           f'{sum(ok)} of {len(paths)} PNGs written: ' + ', '.join(os.path.basename(p) for p in paths))


# -- 1. image / CT route, 2D ------------------------------------------------
px = 1e-5                                              # 10 um pixels
out = os.path.join(run, 'image2D')
syn = timed('synthetic2D', tools.synthetic_image, (200, 200), 20, 0.22, 0.05, 7,
            os.path.join(out, 'synthetic.png'), log=quiet)
truth = syn['truth']
from fdemMicro import segmentation
grey = segmentation.read_image(os.path.join(out, 'synthetic.png'))
budget = 6000
seg = timed('image2D', tools.image_to_mesh, grey, px, None, 3, None, 20, budget, out, log=quiet)
st = seg['stats']
c.close('image2D.porosity', st['porosity'], truth['porosity'], 0.01, relative=False)
c.close('image2D.grainCount', st['grains'], truth['grains'], 0.05)
c.close('image2D.meanGrainSize', st['mean_size_px']*px*1e6, truth['mean_size_px']*px*1e6, 0.05, unit=' um')
mesh = seg['mesh']
c.close('image2D.meshPorosity', mesh.porosity(), truth['porosity'], 0.01, relative=False)
c.close('image2D.elementBudget', len(mesh.T), budget, 0.10)
check_mesh_file('image2D', os.path.join(out, 'image.msh'), mesh, label_lookup(seg['labels'], px))
pictures_written('image2D', [os.path.join(out, f) for f in
                             ('synthetic_picture.png', 'image_segmentation.png', 'image_mesh.png')])

# -- 2. image / CT route, 3D (TIFF stack) -------------------------------------
out = os.path.join(run, 'image3D')
syn3 = timed('synthetic3D', tools.synthetic_image, (40, 40, 40), 12, 0.22, 0.05, 5,
             os.path.join(out, 'synthetic.tif'), log=quiet)
truth3 = syn3['truth']
grey3 = segmentation.read_image(os.path.join(out, 'synthetic.tif'))
seg3 = timed('image3D', tools.image_to_mesh, grey3, px, None, 3, None, 12, 6000, out, log=quiet)
st3 = seg3['stats']
c.close('image3D.porosity', st3['porosity'], truth3['porosity'], 0.01, relative=False)
c.close('image3D.grainCount', st3['grains'], truth3['grains'], 0.05)
c.close('image3D.meanGrainSize', st3['mean_size_px']*px*1e6, truth3['mean_size_px']*px*1e6, 0.05, unit=' um')
c.close('image3D.meshPorosity', seg3['mesh'].porosity(), truth3['porosity'], 0.01, relative=False)
check_mesh_file('image3D', os.path.join(out, 'image.msh'), seg3['mesh'], label_lookup(seg3['labels'], px))

# -- 3. stochastic reconstruction from the 2D truth's pore phase --------------
out = os.path.join(run, 'reconstruction')
target = syn['labels'] == 0
tol = 0.05
rec = timed('reconstruction', tools.reconstruct, target, px, 8e-5, tol, 4000, 2e-5, 3, out, log=quiet)
c.true('reconstruction.S2error', rec['error'] < tol,
       f'S2 error {rec["error"]:.4f} after {rec["iterations"]} swaps (tol {tol}); '
       f'at the start {rec["history"][0]:.4f}')
c.close('reconstruction.porosity', rec['image'].mean(), target.mean(), 0.01, relative=False)
# the S2 of the written image, computed afresh, gives the reported error
err_again = s2.s2_error(s2.s2(rec['image'], len(rec['r']) - 1), s2.s2(target, len(rec['r']) - 1))
c.close('reconstruction.S2errorRecomputed', err_again, rec['error'], 1e-9, relative=False)
rmesh = rec['mesh']
c.close('reconstruction.meshPorosity', rmesh.porosity(), rec['image'].mean(), 0.01, relative=False)
rseeds = rec['seeds'][:, ::-1]*px
check_mesh_file('reconstruction', os.path.join(out, 'reconstruction.msh'), rmesh, seed_lookup(rseeds, rec['pore']))
pictures_written('reconstruction', [os.path.join(out, f) for f in
                                    ('reconstruction_image.png', 'reconstruction_S2.png',
                                     'reconstruction_mesh.png')])

# -- 4. Voronoi grains with pores ---------------------------------------------
out = os.path.join(run, 'voronoiDisc')
disc = domain.Disc(5e-3, 10)
h = 2e-4
vd = timed('voronoiDisc', tools.voronoi_grains, disc, 1e-3, 0.15, 0.22, 'grains', 0, h, 1, out, log=quiet)
vm = vd['mesh']
c.close('voronoiDisc.porosity', vm.porosity(), 0.22, 0.01, relative=False)
c.close('voronoiDisc.meanGrainSize', vm.grain_sizes().mean()*1e3, 1.0, 0.05, unit=' mm')
check_mesh_file('voronoiDisc', os.path.join(out, 'grains.msh'), vm, seed_lookup(vd['seeds'], vd['void']))
check_bisectors('voronoiDisc', vm, vd['seeds'])
groups = set(vm.F_group)
c.true('voronoiDisc.facetGroups', groups == {'top', 'bottom', 'free', 'pores'},
       f'exposed facets in {sorted(groups)} (top, bottom, free, pores)')
pictures_written('voronoiDisc', [os.path.join(out, 'grains_mesh.png')])

out = os.path.join(run, 'voronoiJunctions')
vj = timed('voronoiJunctions', tools.voronoi_grains, domain.Rectangle(6e-3, 6e-3), 1e-3, 0.15, 0.15,
           'junctions', 4e-4, 1e-4, 2, out, log=quiet, origin=(-0.003, 0.015))
c.close('voronoiJunctions.porosity', vj['mesh'].porosity(), 0.15, 0.01, relative=False)
# --origin: the sample placed in a scene (waterJetMicro: beneath the jet);
# the nodes written are the domain's shifted by it, to round-off
shifted = mshio.read_msh22(os.path.join(out, 'grains.msh'))['X'][:, :2]
shift = np.abs(shifted - vj['mesh'].X[:, :2] - np.array([-0.003, 0.015])).max()
c.true('voronoiJunctions.origin', shift < 1e-15,
       f'nodes written at the domain\'s + (-3, 15) mm to {shift:.2g} m (< 1e-15 m)')
check_bisectors('voronoiJunctions', vj['mesh'], vj['seeds'])

out = os.path.join(run, 'voronoiBox')
vb = timed('voronoiBox', tools.voronoi_grains, domain.Box(3e-3, 3e-3, 3e-3), 1e-3, 0.15, 0.2, 'grains', 0,
           2.5e-4, 1, out, log=quiet)
bm = vb['mesh']
c.close('voronoiBox.porosity', bm.porosity(), 0.2, 0.01, relative=False)
c.close('voronoiBox.meanGrainSize', bm.grain_sizes().mean()*1e3, 1.0, 0.05, unit=' mm')
check_mesh_file('voronoiBox', os.path.join(out, 'grains.msh'), bm, seed_lookup(vb['seeds'], vb['void']))
check_bisectors('voronoiBox', bm, vb['seeds'])

# -- 5. fdemSolidFoam on the porous disc (brazilianDiscGBM's case) -------------
case = os.path.join(run, 'discGBM')
shutil.copytree(os.path.join(project, 'tutorials', 'fdemSolidFoam', 'brazilianDiscGBM'), case,
                ignore=shutil.ignore_patterns('log.*', 'VTK', 'postProcessing', '[1-9]*', '0.*'))
shutil.copy(os.path.join(run, 'voronoiDisc', 'grains.msh'), os.path.join(case, 'constant', 'disc.msh'))
shutil.copy(os.path.join(run, 'voronoiDisc', 'grainMaterials'), os.path.join(case, 'constant', 'grainMaterials'))
props = os.path.join(case, 'constant', 'fdemProperties')
text = open(props).read().replace('    free    { type monitor; }',
                                  '    free    { type monitor; }\n    pores   { type monitor; }')
open(props, 'w').write(text)
ctl = os.path.join(case, 'system', 'controlDict')
text = open(ctl).read().replace('endTime         2.4e-04;', 'endTime         1.5e-06;')
open(ctl, 'w').write(text)
t0 = time.time()
with open(os.path.join(case, 'log.fdemSolidFoam'), 'w') as log:
    status = subprocess.call(['fdemSolidFoam'], cwd=case, stdout=log, stderr=subprocess.STDOUT)
timing['fdemSolidFoam'] = time.time() - t0
logtext = open(os.path.join(case, 'log.fdemSolidFoam')).read()
steps = logtext.count('fdemSolid fdemSolid: t = ')
fatal = 'FOAM FATAL' in logtext or 'error' in logtext.lower().replace('errors', '')
c.true('fdemSolidFoam.porousDisc', status == 0 and steps >= 3 and not fatal,
       f'exit status {status}, {steps} monitor steps of 0.5 us (>= 3), no error: {not fatal}; '
       f'{len(vm.T)} elements, {vm.n_grains()} grains, {int((vm.F_group == "pores").sum())} pore facets')

# -- 6. bad input: non-zero exit, message on stderr naming argument, value, what is allowed
bad = os.path.join(run, 'badInput')
os.makedirs(bad, exist_ok=True)
from skimage import io
io.imsave(os.path.join(bad, 'rgb.png'), np.zeros((32, 32, 3), np.uint8), check_contrast=False)


def refused(label, cmd, needles):
    p = subprocess.run(cmd, cwd=bad, capture_output=True, text=True)
    ok = p.returncode != 0 and all(n in p.stderr for n in needles) and 'Traceback' not in p.stderr
    c.true(f'badInput.{label}', ok,
           f'exit status {p.returncode}; stderr naming {needles}: {ok} ({p.stderr.strip()[:120]!r})')


tool = lambda name: os.path.join(tools_dir, name)
refused('colourImage', [tool('imageToMesh'), 'rgb.png', '--pixel-size', '1e-5'],
        ['image', '(32, 32, 3)', 'grey'])
refused('origin', [tool('voronoiGrains'), '--domain', 'rectangle', '--origin', '1', '2', '3', '--out', '.'],
        ['--origin', '1.0 2.0 3.0', '2 finite coordinates'])
refused('porosity', [tool('voronoiGrains'), '--porosity', '0.7', '--out', '.'],
        ['--porosity', '0.7', '[0, 0.6]'])
refused('grainSmallerThanTwoElements', [tool('voronoiGrains'), '--grain-size', '3e-4', '--element-size',
                                        '2e-4', '--out', '.'], ['--grain-size', '0.0003', 'two elements'])
refused('elementBudget', [tool('imageToMesh'), os.path.join(run, 'image2D', 'synthetic.png'), '--pixel-size',
                          '1e-5', '--element-budget', '50'], ['--element-budget', '50', 'half the mean grain'])

refused('calibrationTarget', [tool('calibrateGBM'), '--target-peak', '-1', '--target-slope', '4e9',
                              '--out', '.'], ['--target-peak', '-1', 'positive'])

# -- 7. the calibration's iteration (fdemMicro/calibration.py) on a model
# with a known answer, shaped as the runs are (ucsMicro: the slope falls
# as about w^-0.7 and the pores; the peak as s and, mildly, with w): from
# Table 4's w 150, s 1 to targets at w 12, s 1.6, within 5 % in at most 8
# runs; and the entries written for them
import math
from fdemMicro import calibration


def synthetic_disc(w, s):
    slope = 1e10/(1 + 0.3*w**0.8)
    peak = 3e4*s*(1 + 0.2*math.log(w/50.0)/(1 + 0.05*w))
    return slope, peak


wT, sT = 12.0, 1.6
kT, pT = synthetic_disc(wT, sT)
w, s_, hist, ok = calibration.calibrate(synthetic_disc, pT, kT, w0=150, s0=1, tol=0.05, max_runs=8)
last = hist[-1]
c.true('calibration.converges', ok and abs(last['slopeError']) <= 0.05
       and abs(last['peakError']) <= 0.05 and len(hist) <= 8,
       f"{len(hist)} runs (at most 8): w {w:.4g} (exact {wT}), s {s_:.4g} (exact {sT}); "
       f"slope {100*last['slopeError']:+.2f} %, peak {100*last['peakError']:+.2f} % (tol 5 %)")
entries = calibration.interGrain_entries(12.0, 2.0)
c.true('calibration.entries',
       all(x in entries for x in ('kn          3.4625e+10;', 'ft          2.4e+07;',
                                  'c           1e+08;', 'GI          145.2;', 'GII         3628;')),
       'interGrain at w 12, s 2: k_n 415.5e9/12, f_t 12 MPa x 2, c 50 MPa x 2, '
       'G_I 36.3 x 4, G_II 907 x 4')

print('    times [s]: ' + ', '.join(f'{k} {v:.1f}' for k, v in timing.items()))
c.exit()

"""The command-line tools' work, callable from Python (the tests) as well."""
import json
import math
import os

import numpy as np

from . import domain as domains, meshing, pictures, pores, s2, segmentation, synthetic, voronoi
from .errors import InputError, check_grain_vs_element, check_porosity, check_positive


def _paths(out_dir, name):
    os.makedirs(out_dir, exist_ok=True)
    return lambda suffix: os.path.join(out_dir, name + suffix)


def write_mesh(m, p, out_dir, title='', origin=None):
    m.write(p('.msh'), os.path.join(out_dir, 'grainMaterials'), origin=origin)
    pictures.mesh(p('_mesh.png'), m, title)


def voronoi_grains(dom, grain_size, spread, porosity, pore_kind, pore_size, h, seed,
                   out_dir, name='grains', log=print, origin=None):
    check_porosity('--porosity', porosity)
    if origin is not None and (len(origin) != dom.dim
                               or not all(math.isfinite(c) for c in origin)):
        raise InputError('--origin', ' '.join(str(c) for c in origin),
                         f'{dom.dim} finite coordinates [m] for a {dom.dim}D domain')
    check_positive('--element-size', h)
    check_grain_vs_element('--grain-size', grain_size, h)
    if pore_kind not in ('grains', 'junctions'):
        raise InputError('--pores', pore_kind, 'grains (void grains) or junctions (round pores)')
    if pore_kind == 'junctions' and porosity > 0:
        check_grain_vs_element('--pore-size', pore_size, h)
    rng = np.random.default_rng(seed)
    seeds, mean, cv, it = voronoi.make_seeds(dom, grain_size, spread, rng)
    log(f'{len(seeds)} seeds: mean grain size {mean:.4g} m, spread {cv:.3f} after {it} Lloyd iterations')
    void = np.zeros(len(seeds), bool)
    centres, radius = np.zeros((0, dom.dim)), 0.0
    if pore_kind == 'grains':
        void, phi = pores.void_grains(dom, seeds, porosity, rng)
        log(f'{void.sum()} void grains: porosity {phi:.4f}')
    else:
        centres, radius = pores.junction_pores(dom, seeds, porosity, pore_size, rng)
        log(f'{len(centres)} round pores of diameter {2*radius:.4g} m on grain junctions')
    m = meshing.mesh_voronoi(dom, seeds, void, h, centres, radius)
    log(m.summary())
    p = _paths(out_dir, name)
    write_mesh(m, p, out_dir, origin=origin)
    return dict(mesh=m, seeds=seeds, void=void, pore_centres=centres, pore_radius=radius)


def reconstruct(target, pixel_size, cell_size, tolerance, max_iterations, h, seed, out_dir,
                name='reconstruction', log=print):
    """target: bool image, True = pore."""
    check_positive('--pixel-size', pixel_size)
    check_positive('--cell-size', cell_size)
    check_positive('--element-size', h)
    check_grain_vs_element('--cell-size', cell_size, h)
    target = np.asarray(target, bool)
    check_porosity('porosity of the target image', float(target.mean()))
    rng = np.random.default_rng(seed)
    res = s2.reconstruct(target, cell_size/pixel_size, rng, tolerance, max_iterations, log=log)
    log(f'S2 error {res["error"]:.4f} after {res["iterations"]} swaps (tolerance {tolerance}); '
        f'porosity target {target.mean():.4f}, reconstructed {res["image"].mean():.4f}')
    p = _paths(out_dir, name)
    pictures.images(p('_image.png'), [('target (pores white)', target, 'mask'),
                                      ('reconstructed', res['image'], 'mask'),
                                      ('cells (pores black)', np.where(res['image'], 0, res['labels'] + 1), 'labels')])
    pictures.s2_curves(p('_S2.png'), res['r'], res['s2_target'], res['s2_reconstructed'],
                       res['error'], tolerance, pixel_size, res['history'])
    np.savetxt(p('_S2.dat'), np.c_[res['r']*pixel_size, res['s2_target'], res['s2_reconstructed']],
               header=f'r [m], S2 target, S2 reconstructed; error {res["error"]:.6g} tolerance {tolerance}')
    # The mesh: the cells, pores void; seeds from (row, col[, ...]) pixels to (x, y[, z]) metres
    dom = _image_domain(target.shape, pixel_size)
    seeds_xyz = res['seeds'][:, ::-1]*pixel_size
    m = meshing.mesh_voronoi(dom, seeds_xyz, res['pore'], h)
    log(m.summary())
    write_mesh(m, p, out_dir)
    res['mesh'] = m
    return res


def _image_domain(shape, pixel_size):
    ext = np.array(shape[::-1], float)*pixel_size
    return domains.Rectangle(*ext) if len(shape) == 2 else domains.Box(*ext)


def image_to_mesh(image, pixel_size, threshold, median_size, min_distance, grain_size_px,
                  element_budget, out_dir, name='image', log=print):
    image = segmentation.check_grey(image)
    check_positive('--pixel-size', pixel_size)
    if not element_budget >= 10:
        raise InputError('--element-budget', element_budget, 'at least 10 elements')
    seg = segmentation.segment(image, threshold, median_size, min_distance, grain_size_px)
    labels = seg['labels']
    stats = synthetic.truth(labels)
    check_porosity('porosity of the segmented image', stats['porosity'])
    log(f'threshold {seg["threshold"]:.4g}: porosity {stats["porosity"]:.4f}, {stats["grains"]} grains, '
        f'mean size {stats["mean_size_px"]:.3g} px = {stats["mean_size_px"]*pixel_size:.4g} m')
    dom = _image_domain(image.shape, pixel_size)
    dim = image.ndim
    h = meshing.element_budget_size(dom.measure()*(1 - stats['porosity']), element_budget, dim)
    grain_m = stats['mean_size_px']*pixel_size
    if grain_m < 2*h:
        raise InputError('--element-budget', element_budget,
                         f'a budget whose element size ({h:.4g} m) is at most half the mean grain '
                         f'size ({grain_m:.4g} m): at least '
                         f'{int(math.ceil(element_budget*(2*h/grain_m)**dim))} elements')
    m = meshing.mesh_labels(labels, pixel_size, dom, h)
    h *= (len(m.T)/element_budget)**(1/dim)               # one correction to the budget
    m = meshing.mesh_labels(labels, pixel_size, dom, h)
    log(f'element size {h:.4g} m: ' + m.summary())
    p = _paths(out_dir, name)
    pictures.images(p('_segmentation.png'),
                    [('grey', image, 'grey'), ('median filtered', seg['filtered'], 'grey'),
                     (f'pores (threshold {seg["threshold"]:.3g})', seg['pore'], 'mask'),
                     ('grains (watershed)', labels, 'labels'),
                     ('grain boundaries', seg['boundaries'] | seg['pore'], 'mask')])
    write_mesh(m, p, out_dir)
    import tifffile
    tifffile.imwrite(p('_labels.tif'), labels.astype(np.int32))
    seg.update(mesh=m, stats=stats, h=h)
    return seg


def synthetic_image(shape, grain_size_px, porosity, noise, seed, out_path, log=print):
    rng = np.random.default_rng(seed)
    s = synthetic.generate(shape, grain_size_px, porosity, rng, noise)
    base, ext = os.path.splitext(out_path)
    os.makedirs(os.path.dirname(os.path.abspath(out_path)), exist_ok=True)
    grey8 = np.clip(s['grey']*255, 0, 255).astype(np.uint8)
    if ext.lower() in ('.tif', '.tiff'):
        import tifffile
        tifffile.imwrite(out_path, grey8)
    elif ext.lower() == '.raw':
        grey8.tofile(out_path)
    else:
        if grey8.ndim != 2:
            raise InputError('output', out_path, 'a .tif or .raw file for a 3D stack')
        from skimage import io
        io.imsave(out_path, grey8, check_contrast=False)
    import tifffile
    tifffile.imwrite(base + '_truth.tif', s['labels'].astype(np.int32))
    t = dict(s['truth'])
    t['sizes_px'] = [float(v) for v in t['sizes_px']]
    t['shape'] = list(grey8.shape)
    json.dump(t, open(base + '_truth.json', 'w'), indent=1)
    pictures.images(base + '.png' if ext.lower() != '.png' else base + '_picture.png',
                    [('grey', s['grey'], 'grey'), ('truth: grains', s['labels'], 'labels')])
    log(f'{out_path}: {t["grains"]} grains, mean size {t["mean_size_px"]:.3f} px, '
        f'porosity {t["porosity"]:.4f}')
    return s

"""PNG pictures of each tool's result (matplotlib, Agg: no display)."""
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection


def _grain_colours(n, seed=0):
    # shuffled so that neighbouring ids get different colours
    return plt.cm.tab20(np.random.default_rng(seed).permutation(n) % 20)


def _middle(a):
    return a[a.shape[0]//2] if a.ndim == 3 else a


def images(path, panels, title=''):
    """panels: list of (name, 2D/3D array, kind) with kind 'grey', 'mask'
    or 'labels'; a 3D array is shown by its middle slice."""
    fig, axes = plt.subplots(1, len(panels), figsize=(4*len(panels), 4.2))
    for ax, (name, a, kind) in zip(np.atleast_1d(axes), panels):
        a = _middle(np.asarray(a))
        if kind == 'labels':
            cols = np.vstack([[0, 0, 0, 1], _grain_colours(int(a.max()) + 1)[1:]])
            ax.imshow(cols[a], interpolation='nearest')
        else:
            ax.imshow(a, cmap='gray', interpolation='nearest')
        ax.set_title(name)
        ax.set_axis_off()
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def mesh(path, m, title=''):
    """The mesh: elements coloured by grain, exposed facets by group (pore
    walls red). 3D: the exposed facets seen from an oblique view."""
    fig = plt.figure(figsize=(6.5, 6))
    groups = list(dict.fromkeys(list(m.domain.groups) + ['pores']))
    fcol = {g: plt.cm.Set1(i % 9) for i, g in enumerate(groups)}
    fcol['pores'] = (0.85, 0.0, 0.0, 1.0)
    if m.dim == 2:
        ax = fig.add_subplot(111)
        cols = _grain_colours(m.n_grains() + 1)
        ax.tripcolor(m.X[:, 0]*1e3, m.X[:, 1]*1e3, m.T, facecolors=np.arange(len(m.T)),
                     cmap=matplotlib.colors.ListedColormap(cols[m.grain]), edgecolors='k',
                     linewidth=0.08)
        for g in groups:
            seg = m.X[m.F[m.F_group == g]][:, :, :2]*1e3
            ax.add_collection(LineCollection(seg, colors=[fcol[g]], linewidths=1.2 if g == 'pores' else 2,
                                             label=g))
        ax.set_aspect('equal')
        ax.set_xlabel('x [mm]')
        ax.set_ylabel('y [mm]')
        ax.legend(loc='upper right', fontsize=7)
    else:
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection
        ax = fig.add_subplot(111, projection='3d')
        for g in groups:
            tri = m.X[m.F[m.F_group == g]]*1e3
            if len(tri):
                ax.add_collection3d(Poly3DCollection(tri, facecolors=fcol[g], edgecolors='k',
                                                     linewidths=0.05, alpha=0.9 if g == 'pores' else 0.25))
        lo, hi = m.X.min(axis=0)*1e3, m.X.max(axis=0)*1e3
        ax.set_xlim(lo[0], hi[0]); ax.set_ylim(lo[1], hi[1]); ax.set_zlim(lo[2], hi[2])
        ax.set_xlabel('x [mm]'); ax.set_ylabel('y [mm]'); ax.set_zlabel('z [mm]')
    ax.set_title(title or m.summary()[:90], fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def s2_curves(path, r, s2_target, s2_rec, error, tolerance, pixel_size=None, history=None):
    fig, axes = plt.subplots(1, 2 if history is not None else 1, figsize=(10, 4))
    axes = np.atleast_1d(axes)
    x = r*pixel_size*1e3 if pixel_size else r
    axes[0].plot(x, s2_target, 'k-', label='target')
    axes[0].plot(x, s2_rec, 'r--', label='reconstructed')
    axes[0].axhline(s2_target[0]**2, color='0.6', lw=0.8, label='phi^2')
    axes[0].set_xlabel('r [mm]' if pixel_size else 'r [px]')
    axes[0].set_ylabel('S2(r)')
    axes[0].set_title(f'S2 error {error:.4f} (tolerance {tolerance:g})')
    axes[0].legend()
    if history is not None:
        axes[1].semilogy(history)
        axes[1].axhline(tolerance, color='k', lw=0.8)
        axes[1].set_xlabel('iteration')
        axes[1].set_ylabel('S2 error')
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)

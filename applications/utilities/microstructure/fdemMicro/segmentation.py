"""The image / CT route (report 4.1.2): grey image -> median filter ->
threshold (Otsu, or given) -> watershed grain separation -> grain
boundaries. Pores are the dark phase.

Watershed: on the distance to the pore space (scipy's exact Euclidean
transform), markers at its maxima at least min_distance pixels apart
(default: a third of the expected grain size), so that grains that touch
at a contact narrower than themselves split there.
"""
import os

import numpy as np
from scipy import ndimage
from skimage import feature, filters, io, morphology, segmentation

from .errors import InputError


def read_image(path, raw_shape=None, raw_dtype='uint8'):
    """A grey image (PNG, TIFF, TIFF stack, or .raw with raw_shape) as float
    array, 2D (rows, cols) or 3D (slices, rows, cols)."""
    ext = os.path.splitext(path)[1].lower()
    if not os.path.isfile(path):
        raise InputError('image', path, 'an existing PNG, TIFF or raw file')
    if ext == '.raw':
        if not raw_shape:
            raise InputError('--raw-shape', raw_shape, 'the dimensions of the raw image (e.g. 64 128 128)')
        data = np.fromfile(path, dtype=raw_dtype)
        if data.size != int(np.prod(raw_shape)):
            raise InputError('--raw-shape', raw_shape,
                             f'dimensions whose product is the file\'s {data.size} values of {raw_dtype}')
        image = data.reshape(raw_shape)
    elif ext in ('.tif', '.tiff'):
        import tifffile
        image = tifffile.imread(path)
    else:
        image = io.imread(path)
    return check_grey(image, 'image')


def check_grey(image, argument='image'):
    image = np.asarray(image)
    if image.ndim == 3 and image.shape[-1] in (3, 4) and min(image.shape[:2]) > 4:
        raise InputError(argument, f'array of shape {image.shape}',
                         'a grey image (2D) or a grey stack (3D); this is a colour (RGB/RGBA) image')
    if image.ndim not in (2, 3) or min(image.shape) < 2:
        raise InputError(argument, f'array of shape {image.shape}',
                         'a grey image (2D) or a grey stack (3D)')
    if not np.issubdtype(image.dtype, np.number) or np.issubdtype(image.dtype, np.complexfloating):
        raise InputError(argument, f'dtype {image.dtype}', 'real grey values')
    return image.astype(float)


def segment(image, threshold=None, median_size=3, min_distance=None, grain_size_px=None):
    """Returns dict: filtered image, threshold, pore mask, grain labels
    (0 = pore), boundaries (bool)."""
    image = check_grey(image)
    smooth = ndimage.median_filter(image, size=median_size)
    t = filters.threshold_otsu(smooth) if threshold is None else float(threshold)
    pore = smooth < t
    if pore.all() or not pore.any() and threshold is not None:
        raise InputError('--threshold', threshold,
                         f'a grey level inside the image\'s range [{smooth.min():.4g}, {smooth.max():.4g}]')
    solid = ~pore
    dist = ndimage.distance_transform_edt(solid)
    if min_distance is None:
        min_distance = max(2, int(round((grain_size_px or 12)/3)))
    peaks = feature.peak_local_max(ndimage.gaussian_filter(dist, 1.0), min_distance=int(min_distance),
                                   labels=ndimage.label(solid)[0], exclude_border=False)
    markers = np.zeros(image.shape, int)
    markers[tuple(peaks.T)] = np.arange(1, len(peaks) + 1)
    labels = segmentation.watershed(-dist, markers, mask=solid)
    return dict(filtered=smooth, threshold=t, pore=pore, labels=labels,
                boundaries=segmentation.find_boundaries(labels, mode='inner'))

#!/usr/bin/python3
"""Pictures of the UCS run, PNG in <case>/pictures/:

    rockLast.png          the sample coloured by sigma1 (tension +) with the
                          cracks by mode, at the last write
    rockFirstCrack.png    the same at the first write after the first
                          broken joint
    cracks.png            cracks by mode against time
    energy.png            energy terms against time
    loadDisplacement.png  axial stress (platen force / width, compression
                          +) against axial strain (platen approach /
                          height), the peak: the UCS

    pictures.py [case]    (default: this directory)

The drawing is etc/python/fdemPictures.py. A picture that cannot be made
is listed with the reason; the script always exits 0.
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get('FDEM_PROJECT_DIR')
                                or os.path.join(here, '..', '..', '..'),
                                'etc', 'python'))
try:
    import fdemPictures
except Exception as e:                                # noqa: BLE001
    print(f'pictures: none made: {type(e).__name__}: {e} (etc/python/'
          f'fdemPictures.py of $FDEM_PROJECT_DIR: . etc/bashrc sets it)')
    sys.exit(0)

case = sys.argv[1] if len(sys.argv) > 1 else '.'
W, H = 4e-3, 8e-3                  # sample width and height [m]
load = dict(
    x=lambda c: 100*(c['bottom_uy'] - c['top_uy'])/H,
    y=lambda c: -1e-6*c['top_Fy']/W,
    xlabel='axial strain (platen approach / height) [%]',
    ylabel='axial stress, compression + [MPa]',
    peak=lambda s, e: f'UCS {s:.1f} MPa at {e:.3f} %')
sys.exit(fdemPictures.main(fdemPictures.solidScene, case, load=load))

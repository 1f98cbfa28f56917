#!/usr/bin/python3
"""Pictures of the Brazilian disc run, PNG in <case>/pictures/:

    rockLast.png          the disc coloured by sigma1 (tension +) with the
                          cracks by mode, at the last write
    rockFirstCrack.png    the same at the first write after the first
                          broken joint
    cracks.png            cracks by mode against time
    energy.png            energy terms against time
    loadDisplacement.png  platen load P against the platen closure, the
                          peak and the indirect strength 2 P/(pi D t)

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
D, t = 10e-3, 1.0                  # disc diameter [m], thickness (2D: 1 m)
load = fdemPictures.brazilian_load(D, t)
sys.exit(fdemPictures.main(fdemPictures.solidScene, case, load=load))

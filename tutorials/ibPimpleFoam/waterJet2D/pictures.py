#!/usr/bin/python3
"""Pictures of a water-jet run (waterJet2D, waterJet2DConfined's cases,
waterJet3D), PNG in <case>/pictures/:

    rockLast.png            the rock coloured by sigma1 (tension +) with the
                            cracks by mode, at the last write
    rockFirstCrack.png      the same at the first write after the first
                            broken joint (or, none broken, the first
                            damaged one)
    cracks.png              cracks by mode against time
    energy.png              the solid's energy terms against time
    stagnationPressure.png  the pressure on the rock on the jet's axis
    fluidLast.png           the fluid's velocity and pressure around the
                            rock at the last write
    fluidPeak.png           the same at the write nearest the peak
                            stagnation pressure

    pictures.py [case]      (default: this directory)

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
sys.exit(fdemPictures.main(fdemPictures.jetScene, case))

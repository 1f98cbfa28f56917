"""Cell decomposition (decomposePar method manual) of carriedFragment's
blockMesh, 40 x 60 cells of 0.5 mm over y 0 to 30 mm: processor 0 below
y = argv[1] [m], processor 1 above. The piece starts at y = 8 mm and is
thrown up through it."""
import sys

y_cut = float(sys.argv[1])
nx, ny, h = 40, 60, 0.5e-3
procs = [0 if (j + 0.5) * h < y_cut else 1 for j in range(ny) for i in range(nx)]
print('FoamFile\n{\n    version 2.0;\n    format ascii;\n    class labelList;\n'
      '    object cellDecomposition;\n}\n')
print(len(procs))
print('(')
print('\n'.join(str(p) for p in procs))
print(')')

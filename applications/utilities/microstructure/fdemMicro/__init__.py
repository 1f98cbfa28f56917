"""fdemMicro: rock microstructures for the FDEM grain-based model.

Voronoi grains with pores, stochastic reconstruction from the two-point
correlation S2, segmentation of grey (CT) images, synthetic test images,
and conformal gmsh meshes in the format fdemSolidFoam reads (gmsh 2.2
ASCII, one cell physical group per grain, facet groups incl. "pores").
SI units (metres) throughout.
"""

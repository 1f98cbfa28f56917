"""Reads back what meshing.Mesh.write wrote (gmsh 2.2 ASCII), for checks:
physical names, nodes, and elements with their tags, each element as
written (so that an element written twice, or without a group, shows)."""
import numpy as np


def read_msh22(path):
    text = open(path).read()

    def section(name):
        return text.split(f'${name}\n', 1)[1].split(f'$End{name}', 1)[0].strip().split('\n')

    names = {}
    for line in section('PhysicalNames')[1:]:
        d, t, n = line.split(maxsplit=2)
        names[(int(d), int(t))] = n.strip('"')
    nodes = section('Nodes')
    X = np.array([[float(v) for v in l.split()[1:4]] for l in nodes[1:int(nodes[0]) + 1]])
    elements = []
    for l in section('Elements')[1:]:
        v = [int(x) for x in l.split()]
        ntags = v[2]
        elements.append((v[1], v[3:3 + ntags], np.array(v[3 + ntags:]) - 1))
    return dict(names=names, X=X, elements=elements)

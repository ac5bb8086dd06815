#!/usr/bin/python3
"""Maps a tube onto the cylinder from Python, samples a per-vertex attribute on a
regular grid of the cylinder and saves the picture (matplotlib, Agg backend: no display).

usage: PYTHONPATH=build/python /usr/bin/python3 examples/python/map_and_sample.py [OUT.png]

The tube is made here with NumPy: a bent, bulging pipe, and its attribute is the
distance of each vertex from the pipe's centre line (its local radius). The map starts
at the end at (4, 0, 0) and puts u = 0 on the inner wall (the vertex nearest
(2.5, 0, 0)), so the bulge, larger on the outer wall, is the bright spot at u = 1/2.
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import cylindrical_parameterization as cp


def bulging_bent_pipe(around=96, along=160):
    """Vertices (n, 3) and faces (m, 3) of a pipe along a quarter circle of radius 4,
    with a bulge at a third of its length; and the local radius of every vertex."""
    t = np.linspace(0, 1, along + 1)                        # along the centre line
    a = 2 * np.pi * np.arange(around) / around              # around it
    radius = 1 + 0.6 * np.exp(-((t - 1 / 3) / 0.08) ** 2) * (1 + 0.5 * np.cos(a[:, None]))
    bend = 0.5 * np.pi * t
    centre = np.stack([4 * np.cos(bend), 4 * np.sin(bend), 0 * t])        # (3, along+1)
    normal = np.stack([np.cos(bend), np.sin(bend), 0 * t])               # towards the outside
    binormal = np.array([0.0, 0.0, 1.0])[:, None]
    p = (centre[:, None, :] + radius[None] * (np.cos(a)[None, :, None] * normal[:, None, :] +
                                              np.sin(a)[None, :, None] * binormal[:, None, :]))
    vertices = p.transpose(2, 1, 0).reshape(-1, 3)          # ring by ring
    i, j = np.meshgrid(np.arange(around), np.arange(along), indexing="ij")
    k = lambda i, j: (i % around) + around * j
    faces = np.concatenate([np.stack([k(i, j), k(i, j + 1), k(i + 1, j)], -1).reshape(-1, 3),
                            np.stack([k(i + 1, j), k(i, j + 1), k(i + 1, j + 1)], -1).reshape(-1, 3)])
    return vertices, faces, radius.T.reshape(-1)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "python_attribute_image.png"
    vertices, faces, local_radius = bulging_bent_pipe()
    check = cp.check_tube(vertices, faces)
    assert check.ok, check.message

    # the tool's defaults (progressive, optimal height), oriented as said above
    result = cp.parameterize(vertices, faces, start_boundary=(4, 0, 0), angle_origin=(2.5, 0, 0))
    assert cp.check_map(vertices, faces, result).ok
    r = result.report
    print("mapped %d faces: height %.4f, symmetric stretch %.4f, %d flipped faces, %.2f s" %
          (len(faces), result.height, r["symmetric_stretch"], r["flipped_faces"], sum(r["seconds"].values())))

    nu, nv = 512, int(round(512 * result.height / (2 * np.pi)))  # square pixels on the unrolled cylinder
    images = cp.geometry_image(vertices, faces, result, nu, nv, attributes={"radius": local_radius})

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.6), constrained_layout=True)
    extent = (0, 1, 0, result.height)
    shown = left.imshow(images["radius"][..., 0], origin="lower", extent=extent, aspect="auto", cmap="magma")
    fig.colorbar(shown, ax=left, label="local radius")
    left.set(title="radius sampled on the cylinder", xlabel="u (turns)", ylabel="v")
    right.imshow(0.5 + 0.5 * images["normals"], origin="lower", extent=extent, aspect="auto")
    right.set(title="normal map (x, y, z as r, g, b)", xlabel="u (turns)")
    fig.savefig(out, dpi=100)
    print("wrote", out)


if __name__ == "__main__":
    main()

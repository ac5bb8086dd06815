# Shared by the module's tests: the tool and generator CTest names in the environment,
# OFF and OBJ files read and written with NumPy, small generated tubes (the suite stays fast).
import json
import os
import subprocess

import numpy as np
import pytest

TOOL = os.environ.get("CYLINDRICAL_TOOL", "build/bin/cylindrical_parameterization")
GENERATOR = os.environ.get("CYLINDRICAL_GENERATE_TUBE", "build/bin/generate_tube")


def read_off(path):
    words = [w for line in open(path) for w in line.split("#")[0].split()]
    assert words[0] == "OFF"
    n, m = int(words[1]), int(words[2])
    xyz = np.array(words[4:4 + 3 * n], dtype=np.float64).reshape(n, 3)
    rows = np.array(words[4 + 3 * n:4 + 3 * n + 4 * m], dtype=np.int64).reshape(m, 4)
    assert (rows[:, 0] == 3).all()
    return xyz, rows[:, 1:].copy()


def write_off(path, vertices, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(vertices), len(faces)))
        for p in vertices:
            f.write("%s %s %s\n" % tuple(repr(float(x)) for x in p))
        for t in faces:
            f.write("3 %d %d %d\n" % tuple(t))


def read_obj(path):
    """v (n, 3), vt (k, 2), and per face its vertex and vt indices (0-based)."""
    v, vt, fv, ft = [], [], [], []
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            v.append([float(x) for x in w[1:4]])
        elif w[0] == "vt":
            vt.append([float(x) for x in w[1:3]])
        elif w[0] == "f":
            corners = [c.split("/") for c in w[1:]]
            fv.append([int(c[0]) - 1 for c in corners])
            ft.append([int(c[1]) - 1 for c in corners])
    return np.array(v), np.array(vt), np.array(fv), np.array(ft)


def run_tool(tmp_path, off, *options):
    """Runs the tool on `off`; returns (completed process, OBJ path, stats dict or None)."""
    obj, stats = tmp_path / "map.obj", tmp_path / "stats.json"
    done = subprocess.run([TOOL, str(off), "-o", str(obj), "--quiet", "--stats-json", str(stats), *options],
                          capture_output=True, text=True, timeout=60)
    return done, obj, (json.load(open(stats)) if done.returncode == 0 else None)


def generate(tmp_path_factory, shape, faces):
    path = tmp_path_factory.mktemp("tubes") / ("%s_%d.off" % (shape, faces))
    subprocess.run([GENERATOR, shape, str(faces), str(path)], check=True, capture_output=True, timeout=60)
    return path


@pytest.fixture(scope="session")
def bent_off(tmp_path_factory):
    return generate(tmp_path_factory, "bent", 2000)


@pytest.fixture(scope="session")
def knot_off(tmp_path_factory):
    return generate(tmp_path_factory, "knot", 3000)


def straight_tube(around=16, along=8, length=4.0):
    """A straight tube of radius 1 as arrays: ring j at z = length j / along."""
    i, j = np.meshgrid(np.arange(around), np.arange(along + 1))
    angle = 2 * np.pi * i / around
    vertices = np.stack([np.cos(angle), np.sin(angle), length * j / along], axis=-1).reshape(-1, 3)
    k = lambda a, b: (a % around) + around * b
    faces = []
    for b in range(along):
        for a in range(around):
            faces.append([k(a, b), k(a + 1, b), k(a, b + 1)])
            faces.append([k(a + 1, b), k(a + 1, b + 1), k(a, b + 1)])
    return vertices, np.array(faces, dtype=np.int64)
